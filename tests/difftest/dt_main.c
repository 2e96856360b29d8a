/* SPDX-License-Identifier: MIT */
/** \file dt_main.c — cubeshim-difftest: run generated or replayed GL call sequences on the
 * current GL and print a transcript (issue 4, part 7).
 *
 *   cubeshim-difftest [--seed S] [--count N] [--mask] [--notes] [--png DIR] [--no-image]
 *                     [--no-fork] [--no-warm] [--seq-timeout SECONDS] [--exact-filtering]
 *   cubeshim-difftest --seeds A,B,C ...            the sequences of these seeds
 *   cubeshim-difftest --gen [--seed S]             print sequence S's op lines, run nothing
 *   cubeshim-difftest --generator 1|2 ...          which generator makes a seed's sequence
 *                                                  (dt.h; 2, planar convex quads, default)
 *   cubeshim-difftest --replay FILE|- [--mask] ...  run the op lines of FILE (sequences
 *                                                  separated by lines "---")
 *   cubeshim-difftest --no-seamless ...            glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS) sent
 *                                                  as glDisable (the image rule's seamless band)
 *   cubeshim-difftest --flush-ends ...             a glFlush after every glEnd and glRect (D17)
 *   cubeshim-difftest --reselect-unit ...          before every draw outside lists, unit 0 made
 *                                                  active and then the active unit again (D18)
 *   cubeshim-difftest --incomplete-notes ...       `N <k> INC unit=<u>` before a draw with an
 *                                                  enabled cube map not cube complete (D21)
 *   cubeshim-difftest --tex-jitter AXIS ...        every unit's texture matrix rotated by 1e-5
 *                                                  radian about AXIS for each draw (D22)
 *   cubeshim-difftest --whole-prims ...            GL_LINES, GL_TRIANGLES and GL_QUADS draws
 *                                                  without an incomplete last primitive (D25)
 *   cubeshim-difftest --hulls ...                  `N <k> HULL x0 y0 x1 y1 ...` after a draw of a
 *                                                  quad or polygon not convex in the window: its
 *                                                  window vertices (D26)
 *   cubeshim-difftest --check-profile ...          no transcript: where the sequences sample a
 *                                                  cube outside --exact-filtering's profile
 *                                                  (dt_profile.c; `N <k> P ...` lines)
 *
 * Each sequence gets a fresh OSMesa compatibility context with a DT_WIDTH x DT_HEIGHT RGBA framebuffer
 * (a crash or leftover state cannot leak into the next one).  Transcript, per sequence:
 *
 *   S <seed> [generator=<n>]                   generator=n: a generated sequence
 *   <k> <op line> | e=<errors> [results]      every glGetError after the op, then what it read
 *   N <k> D1 unit=<u>                         --notes: see dt_judge.c
 *   N <k> D7                                  --notes: a GetTexImage of an image Mesa may have lost
 *   N <k> INC unit=<u>                        --incomplete-notes: see dt_judge.c (D21)
 *   X <seed> signal|exit <n>                  the sequence's process died (one per sequence)
 *   I <w> <h> <base64 of zlib-compressed RGBA rows, bottom row first>
 *   E <seed>
 *
 * The harness (difftest.py) runs the same sequences on the raw host and through cubeshim and
 * compares the transcripts.  Exit 0; 2 on bad usage; 77 when no OSMesa context can be made.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "dt.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

struct options {
    uint64_t seed;
    long count;
    int gen, image, fork, warm, check, seq_timeout;
    const char *replay, *png, *seeds;
    struct dt_exec_opts x;
};

static unsigned char framebuffer[DT_WIDTH * DT_HEIGHT * 4];

static OSMesaContext make_context(void)
{
    const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 16, OSMESA_STENCIL_BITS, 0,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0,
    };
    OSMesaContext c = OSMesaCreateContextAttribs(attribs, NULL);
    memset(framebuffer, 0, sizeof framebuffer);
    if (c && !OSMesaMakeCurrent(c, framebuffer, GL_UNSIGNED_BYTE, DT_WIDTH, DT_HEIGHT)) {
        OSMesaDestroyContext(c);
        c = NULL;
    }
    return c;
}

uint64_t dt_hash(const void *p, size_t n)
{
    const unsigned char *b = p;
    uint64_t h = 0xcbf29ce484222325ull;                /* FNV-1a */
    for (size_t k = 0; k < n; k++)
        h = (h ^ b[k]) * 0x100000001b3ull;
    return h;
}

void dt_print_image(FILE *out, const unsigned char *rgba, int w, int h)
{
    static const char b64[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    unsigned char z[DT_WIDTH * DT_HEIGHT * 4 + 1024];
    uLongf zn = sizeof z;
    if (compress2(z, &zn, rgba, (uLong)w * (uLong)h * 4, 6) != Z_OK)
        zn = 0;
    fprintf(out, "I %d %d ", w, h);
    for (uLongf k = 0; k < zn; k += 3) {
        unsigned v = (unsigned)z[k] << 16 | (k + 1 < zn ? (unsigned)z[k + 1] << 8 : 0) |
                     (k + 2 < zn ? z[k + 2] : 0);
        char q[5] = { b64[v >> 18 & 63], b64[v >> 12 & 63],
                      k + 1 < zn ? b64[v >> 6 & 63] : '=', k + 2 < zn ? b64[v & 63] : '=', 0 };
        fputs(q, out);
    }
    fputc('\n', out);
}

static const char *error_name(GLenum e)
{
    switch (e) {
    case GL_INVALID_ENUM: return "INVALID_ENUM";
    case GL_INVALID_VALUE: return "INVALID_VALUE";
    case GL_INVALID_OPERATION: return "INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "OUT_OF_MEMORY";
    default: return NULL;
    }
}

/* Every error flag the GL has set (GL may keep several), in the order it returns them. */
static int print_errors(FILE *out)
{
    GLenum e;
    int n = 0;
    fputs("e=", out);
    while (n < 8 && (e = glGetError()) != GL_NO_ERROR) {
        const char *name = error_name(e);
        if (name)
            fprintf(out, "%s%s", n ? "," : "", name);
        else
            fprintf(out, "%s0x%X", n ? "," : "", e);
        n++;
    }
    if (!n)
        fputs("0", out);
    return n;
}

/* --reselect-unit (the D18 rule, README): the active texture unit selected away and back.  GL
 * 1.3 2.7: ActiveTexture selects the unit later commands address; the pair leaves the state as
 * it was (Appendix A, rule 1: the draw after it must draw the same).  Its errors (none, unless
 * the GL is inside a glBegin of its own, D12) are dropped: only this run's image is read. */
static void reselect_unit(void)
{
    GLint unit = GL_TEXTURE0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &unit);
    glActiveTexture(GL_TEXTURE0);
    glActiveTexture((GLenum)unit);
    while (glGetError() != GL_NO_ERROR) {
    }
}

/* --tex-jitter AXIS (the D22 rule, README): before every draw outside lists (not a list call),
 * each unit's texture matrix T (with AXIS mx+ ... m0: the modelview matrix) becomes R T, R a
 * rotation by 1e-5 radian about AXIS (x+ x- y+ y- z+ z-; 0: the same calls, no angle), and T
 * again after the draw.  GL 1.3 2.1.1: "individual results of floating-point operations are
 * accurate to about 1 part in 10^5"; a texture lookup moves by about that much, so a pixel changes only where its lookup lies that close to a
 * texel edge.  Errors of these calls are dropped (inside a glBegin left open, D12, they fail). */
static GLfloat jitter_saved[4][16];

static void tex_jitter(const char *axis, int on)
{
    static const char *axes[7] = { "x+", "x-", "y+", "y-", "z+", "z-", "0" };   /* 0: no angle */
    int a = 0, mv = axis[0] == 'm';          /* mAXIS: the modelview matrix instead */
    axis += mv;
    while (a < 7 && strcmp(axes[a], axis))
        a++;
    if (a == 7)
        return;
    GLfloat angle = a == 6 ? 0.0f : (a & 1 ? -1e-5f : 1e-5f) * 57.29578f;
    GLint active = GL_TEXTURE0, mode = GL_MODELVIEW, units = 1;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    glMatrixMode(mv ? GL_MODELVIEW : GL_TEXTURE);
    for (GLint u = 0; u < (mv ? 1 : units) && u < 4; u++) {
        if (!mv)
            glActiveTexture(GL_TEXTURE0 + (GLenum)u);
        if (on) {
            glGetFloatv(mv ? GL_MODELVIEW_MATRIX : GL_TEXTURE_MATRIX, jitter_saved[u]);
            glLoadIdentity();
            glRotatef(angle, a / 2 == 0 || a == 6, a / 2 == 1, a / 2 == 2);
            glMultMatrixf(jitter_saved[u]);
        } else {
            glLoadMatrixf(jitter_saved[u]);
        }
    }
    glActiveTexture((GLenum)active);
    glMatrixMode((GLenum)mode);
    while (glGetError() != GL_NO_ERROR) {
    }
}

static int jittered(const struct options *o, const struct dt_op *op, int compiling)
{
    return o->x.tex_jitter && !compiling && dt_is_draw(op->name) &&
           strcmp(op->name, "CallList") && strcmp(op->name, "CallLists");
}

/* One op line: notes, the op, its errors, its results.  *compiling follows NewList/EndList
 * (with --notes, the list's mode: GL_COMPILE or GL_COMPILE_AND_EXECUTE). */
static void run_line(const struct options *o, int k, const char *line, int *compiling)
{
    struct dt_op op;
    char err[128];
    struct dt_buf res = { 0 };
    dt_buf_printf(&res, "%s", "");
    if (!dt_parse(line, &op, err, sizeof err)) {
        printf("%d %s | parse-error %s\n", k, line, err);
        dt_buf_free(&res);
        return;
    }
    if (!*compiling && dt_is_draw(op.name))
        dt_note_draw(&o->x, k, stdout);
    if ((!*compiling || *compiling == GL_COMPILE_AND_EXECUTE) && dt_is_draw(op.name) &&
        o->x.incomplete_notes)
        dt_note_incomplete(k, stdout);
    if (!*compiling && dt_is_draw(op.name) && o->x.reselect_unit)
        reselect_unit();
    dt_note_before(&o->x, &op, *compiling, k, stdout);
    int jitter = jittered(o, &op, *compiling);
    if (jitter)
        tex_jitter(o->x.tex_jitter, 1);
    dt_exec_compiling = *compiling;
    dt_exec(&op, &o->x, &res);
    printf("%d %s | ", k, line);
    GLint mode = 0;
    int failed = print_errors(stdout);
    if (jitter)
        tex_jitter(o->x.tex_jitter, 0);
    printf("%s\n", res.p);
    dt_buf_free(&res);
    dt_note_after(&o->x, &op, *compiling, failed);
    if (o->x.hulls && (!*compiling || *compiling == GL_COMPILE_AND_EXECUTE))
        dt_note_hulls(&op, &o->x, k, stdout);
    /* whether a list is being compiled, as the GL itself says (a query executes at once) */
    glGetIntegerv(GL_LIST_INDEX, &mode);
    while (glGetError() != GL_NO_ERROR) {
    }
    *compiling = mode != 0;
    if (*compiling && (o->x.notes || o->x.incomplete_notes || o->x.hulls)) {      /* the notes tell GL_COMPILE from COMPILE_AND_EXECUTE */
        glGetIntegerv(GL_LIST_MODE, &mode);
        while (glGetError() != GL_NO_ERROR) {
        }
        *compiling = (int)mode;
    }
}

/* The sequences being run are generated (their S line names the generator: a seed is a
 * sequence only with it), not replayed. */
static int generated;

static int run_sequence(const struct options *o, uint64_t seed, char *text)
{
    OSMesaContext c = make_context();
    if (!c)
        return 0;
    dt_exec_reset(&o->x);
    dt_note_reset();
    while (glGetError() != GL_NO_ERROR) {
    }
    if (generated)
        printf("S %llu generator=%d\n", (unsigned long long)seed, dt_gen_version);
    else
        printf("S %llu\n", (unsigned long long)seed);
    if (o->check) {
        dt_profile_check(&o->x, text, stdout);
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(c);
        printf("E %llu\n", (unsigned long long)seed);
        fflush(stdout);
        return 1;
    }
    int k = 0, compiling = 0;
    for (char *save = NULL, *line = strtok_r(text, "\n", &save); line;
         line = strtok_r(NULL, "\n", &save)) {
        if (line[0] == '#' || line[0] == '\0')
            continue;
        run_line(o, k++, line, &compiling);
    }
    /* A list the sequence left open is ended before the frame is read.  GL 1.3 5.4: "If mode
     * is COMPILE_AND_EXECUTE then commands are executed as they are compiled into the display
     * list", so ending it changes no pixel; but Mesa 22.3 draws the primitives such a list
     * compiled since its last state change only when the list (or the state) changes, and
     * glFinish/glReadPixels do not make it (README, "Mesa findings"). */
    if (compiling) {
        glEndList();
        while (glGetError() != GL_NO_ERROR) {
        }
    }
    glFinish();
    static unsigned char px[DT_WIDTH * DT_HEIGHT * 4];
    glReadPixels(0, 0, DT_WIDTH, DT_HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, px);
    if (o->image)
        dt_print_image(stdout, px, DT_WIDTH, DT_HEIGHT);
    if (o->png) {
        char path[4096];
        snprintf(path, sizeof path, "%s/seq-%llu%s.png", o->png, (unsigned long long)seed,
                 o->x.mask ? "-mask" : "");
        if (!dt_write_png(path, px, DT_WIDTH, DT_HEIGHT))
            fprintf(stderr, "cubeshim-difftest: error: cannot write %s\n", path);
    }
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(c);
    printf("E %llu\n", (unsigned long long)seed);
    fflush(stdout);
    return 1;
}

/* One context made current (and destroyed) in the parent before the first sequence forks: the
 * driver's screen, and the layer's once-per-process work (resolving the host's commands, clip's
 * probe of how the host splits quads, cached per renderer) are then done once and inherited,
 * instead of once per sequence (for clip, 20 ms of an empty sequence's 27).  Every sequence
 * still makes its own fresh context; nothing of this one's GL state exists in the child.
 * Threads do not survive fork: llvmpipe's rasterizer threads, made with the screen, would be
 * missing in every child, so this is done only when llvmpipe makes none (LP_NUM_THREADS=0,
 * which the program sets when it is unset: a 32x32 frame gains nothing from them).  Mesa's
 * shader cache still fills from the children (measured: a warm run from an empty cache leaves
 * the next run as fast as a cold run does). */
static void warm_up(void)
{
    setenv("LP_NUM_THREADS", "0", 0);
    if (strcmp(getenv("LP_NUM_THREADS"), "0") != 0)
        return;
    OSMesaContext c = make_context();
    if (c) {
        OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(c);
    }
}

/* Each sequence in its own child process (unless --no-fork): no state of one sequence can reach
 * the next through the process (Mesa's softpipe does carry some: README, "Mesa findings"), and a
 * crash costs one sequence, reported as `X <seed> <status>`. */
static int run_isolated(const struct options *o, uint64_t seed, char *text)
{
    if (!o->fork)
        return run_sequence(o, seed, text);
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0)
        return run_sequence(o, seed, text);
    if (pid == 0) {
        alarm((unsigned)o->seq_timeout);   /* a hang costs one sequence too (SIGALRM) */
        int ok = run_sequence(o, seed, text);
        fflush(stdout);
        _exit(ok ? 0 : 77);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 77)
        return 0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        printf("\nX %llu %s %d\n", (unsigned long long)seed,
               WIFSIGNALED(status) ? "signal" : "exit",
               WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
        fflush(stdout);
    }
    return 1;
}

static char *read_file(const char *path)
{
    FILE *f = strcmp(path, "-") ? fopen(path, "r") : stdin;
    if (!f)
        return NULL;
    struct dt_buf b = { 0 };
    char line[DT_LINE];
    while (fgets(line, sizeof line, f))
        dt_buf_printf(&b, "%s", line);
    if (f != stdin)
        fclose(f);
    if (!b.p)
        dt_buf_printf(&b, "%s", "");
    return b.p;
}

static uint64_t replay_seed(const char *text)
{
    const char *p = strstr(text, "# seed:");
    return p ? strtoull(p + 7, NULL, 10) : 0;
}

/* The sequences of a replay text: separated by lines "---", each labelled by its "# seed:"
 * comment, or by its index. */
static int run_replay(const struct options *o, char *text)
{
    uint64_t index = 0;
    for (char *part = text; part; index++) {
        char *next = strstr(part, "\n---");
        if (next) {
            *next = '\0';
            next = strchr(next + 1, '\n');
            next = next ? next + 1 : NULL;
        }
        uint64_t label = strstr(part, "# seed:") ? replay_seed(part) : index;
        if (!run_isolated(o, label, part))
            return 0;
        part = next;
    }
    return 1;
}

static int usage(void);

/* --seeds A,B,C: the generated sequences of these seeds (the harness's re-runs of a batch). */
static int run_seed_list(const struct options *o)
{
    for (const char *p = o->seeds; *p;) {
        char *end = NULL;
        uint64_t seed = strtoull(p, &end, 10);
        if (end == p)
            return usage();
        struct dt_buf b = { 0 };
        dt_generate(seed, &b);
        int ok = run_isolated(o, seed, b.p);
        dt_buf_free(&b);
        if (!ok)
            return 77;
        p = *end == ',' ? end + 1 : end;
    }
    return 0;
}

static int usage(void)
{
    fprintf(stderr, "usage: cubeshim-difftest [--seed S] [--count N] [--seeds A,B,...] [--gen] [--generator 1|2]\n"
                    "                         [--replay FILE|-]\n"
                    "                         [--mask] [--notes] [--png DIR] [--no-image] [--no-fork]\n"
                    "                         [--no-warm] [--seq-timeout SECONDS] [--exact-filtering]\n"
                    "                         [--check-profile] [--bgra-as-rgba] [--no-seamless]\n"
                    "                         [--flush-ends] [--reselect-unit] [--incomplete-notes]\n"
                    "                         [--tex-jitter [m]x+|x-|y+|y-|z+|z-|0] [--whole-prims] [--hulls]\n");
    return 2;
}

static int parse_args(int argc, char **argv, struct options *o)
{
    for (int k = 1; k < argc; k++) {
        const char *a = argv[k], *v = k + 1 < argc ? argv[k + 1] : NULL;
        char *end = NULL;
        if (!strcmp(a, "--seed") && v) {
            errno = 0;
            o->seed = strtoull(v, &end, 10), k++;
            if (errno || *end) return 0;
        } else if (!strcmp(a, "--count") && v) {
            o->count = strtol(v, &end, 10), k++;
            if (*end || o->count < 0) return 0;
        } else if (!strcmp(a, "--seq-timeout") && v) {
            o->seq_timeout = (int)strtol(v, &end, 10), k++;
            if (*end || o->seq_timeout < 1) return 0;
        } else if (!strcmp(a, "--seeds") && v) {
            o->seeds = v, k++;
        } else if (!strcmp(a, "--replay") && v) {
            o->replay = v, k++;
        } else if (!strcmp(a, "--generator") && v) {
            dt_gen_version = (int)strtol(v, &end, 10), k++;
            if (*end || dt_gen_version < 1 || dt_gen_version > DT_GEN_VERSION_MAX) {
                fprintf(stderr, "cubeshim: error: cubeshim-difftest: --generator takes 1 or 2, not '%s'\n", v);
                return 0;
            }
        } else if (!strcmp(a, "--png") && v) {
            o->png = v, k++;
        } else if (!strcmp(a, "--gen")) o->gen = 1;
        else if (!strcmp(a, "--exact-filtering")) dt_gen_exact_filtering = 1;
        else if (!strcmp(a, "--mask")) o->x.mask = 1;
        else if (!strcmp(a, "--notes")) o->x.notes = 1;
        else if (!strcmp(a, "--bgra-as-rgba")) o->x.bgra_as_rgba = 1;
        else if (!strcmp(a, "--no-seamless")) o->x.no_seamless = 1;
        else if (!strcmp(a, "--flush-ends")) o->x.flush_ends = 1;
        else if (!strcmp(a, "--reselect-unit")) o->x.reselect_unit = 1;
        else if (!strcmp(a, "--incomplete-notes")) o->x.incomplete_notes = 1;
        else if (!strcmp(a, "--tex-jitter") && v) o->x.tex_jitter = v, k++;
        else if (!strcmp(a, "--whole-prims")) o->x.whole_prims = 1;
        else if (!strcmp(a, "--hulls")) o->x.hulls = 1;
        else if (!strcmp(a, "--no-image")) o->image = 0;
        else if (!strcmp(a, "--no-fork")) o->fork = 0;
        else if (!strcmp(a, "--no-warm")) o->warm = 0;
        else if (!strcmp(a, "--check-profile")) o->check = 1;
        else return 0;
    }
    return 1;
}

int main(int argc, char **argv)
{
    struct options o = { .seed = 1, .count = 1, .image = 1, .fork = 1, .warm = 1,
                         .seq_timeout = 120 };
    if (!parse_args(argc, argv, &o))
        return usage();
    static char outbuf[1 << 16];
    setvbuf(stdout, outbuf, _IOFBF, sizeof outbuf);
    if (o.gen) {
        struct dt_buf b = { 0 };
        dt_generate(o.seed, &b);
        printf("# seed: %llu\n# generator: %d\n%s", (unsigned long long)o.seed, dt_gen_version,
               b.p ? b.p : "");
        dt_buf_free(&b);
        return 0;
    }
    if (o.png && !dt_png_load())
        return 2;
    if (o.warm)
        warm_up();
    if (o.replay) {
        char *text = read_file(o.replay);
        if (!text) {
            fprintf(stderr, "cubeshim-difftest: error: cannot read %s: %s\n", o.replay,
                    strerror(errno));
            return 2;
        }
        int ok = run_replay(&o, text);
        free(text);
        return ok ? 0 : 77;
    }
    generated = 1;
    if (o.seeds)
        return run_seed_list(&o);
    for (long n = 0; n < o.count; n++) {
        struct dt_buf b = { 0 };
        dt_generate(o.seed + (uint64_t)n, &b);
        int ok = run_isolated(&o, o.seed + (uint64_t)n, b.p);
        dt_buf_free(&b);
        if (!ok) {
            fprintf(stderr, "cubeshim-difftest: error: no OSMesa compatibility context\n");
            return 77;
        }
    }
    return 0;
}
