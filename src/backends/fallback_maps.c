/* SPDX-License-Identifier: MIT */
/** \file fallback_maps.c — the sphere and paraboloid maps, resampled from a cube's faces on the
 * CPU, cached per cube object; and the vertex and texture-environment helpers both fallbacks use.
 *
 * A build reads the base level of the six host face textures with glGetTexImage, fills every map
 * texel with the cube sampled at the direction that texel stands for (the spec's face selection
 * and face coordinates from src/core, the faces' own magnification filter, clamped to the face's
 * edge as a non-seamless cube map is), uploads the maps and frees the copy.  Only the host's
 * pixel-store state and the active unit's 2D binding are touched, and both are restored.
 */
#include "fallback_maps.h"

#include "cs_core.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* ---------------------------------------------------------------------------------------- */
/* Host pixel-store state: the program's, set aside for our glGetTexImage / glTexImage2D. */

static const GLenum pack_names[] = {
    GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_IMAGE_HEIGHT,
    GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_IMAGES, GL_PACK_ALIGNMENT,
    GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_IMAGE_HEIGHT,
    GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_IMAGES, GL_UNPACK_ALIGNMENT,
};
#define N_PACK (sizeof pack_names / sizeof pack_names[0])

struct pixel_store {
    GLint v[N_PACK];
    GLint pack_buffer, unpack_buffer;
    GLint binding_2d;
};

static bool has_pbo(const struct cs_context *c)
{
    return c->info.major * 10 + c->info.minor >= 21 && c->host->glBindBuffer;
}

static void store_save(struct cs_context *c, struct pixel_store *s)
{
    const struct cs_host *h = c->host;
    for (size_t i = 0; i < N_PACK; i++) {
        h->glGetIntegerv(pack_names[i], &s->v[i]);
        GLint def = pack_names[i] == GL_PACK_ALIGNMENT || pack_names[i] == GL_UNPACK_ALIGNMENT;
        if (s->v[i] != def)
            h->glPixelStorei(pack_names[i], def);
    }
    s->pack_buffer = s->unpack_buffer = 0;
    if (has_pbo(c)) {
        h->glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &s->pack_buffer);
        h->glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &s->unpack_buffer);
        if (s->pack_buffer)
            h->glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        if (s->unpack_buffer)
            h->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    }
    h->glGetIntegerv(GL_TEXTURE_BINDING_2D, &s->binding_2d);
}

static void store_restore(struct cs_context *c, const struct pixel_store *s)
{
    const struct cs_host *h = c->host;
    for (size_t i = 0; i < N_PACK; i++) {
        GLint def = pack_names[i] == GL_PACK_ALIGNMENT || pack_names[i] == GL_UNPACK_ALIGNMENT;
        if (s->v[i] != def)
            h->glPixelStorei(pack_names[i], s->v[i]);
    }
    if (s->pack_buffer)
        h->glBindBuffer(GL_PIXEL_PACK_BUFFER, (GLuint)s->pack_buffer);
    if (s->unpack_buffer)
        h->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, (GLuint)s->unpack_buffer);
    h->glBindTexture(GL_TEXTURE_2D, (GLuint)s->binding_2d);
}

/* ---------------------------------------------------------------------------------------- */
/* The faces, read back for one build */

struct faces {
    int size;
    bool linear;                  /* the faces' magnification filter */
    GLint min_filter, mag_filter;
    GLenum base_format;           /* what the map keeps when it keeps the cube's format */
    unsigned char *px[6];         /* RGBA8; row j holds t in [j/size, (j+1)/size) */
};

static void faces_free(struct faces *f)
{
    for (int i = 0; i < 6; i++)
        free(f->px[i]);
    memset(f, 0, sizeof *f);
}

/* The base format of the bound 2D texture's level, from its component sizes. */
static GLenum base_format_of(const struct cs_host *h, GLint level)
{
    GLint r = 0, a = 0, l = 0, in = 0;
    h->glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_RED_SIZE, &r);
    h->glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_ALPHA_SIZE, &a);
    h->glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_LUMINANCE_SIZE, &l);
    h->glGetTexLevelParameteriv(GL_TEXTURE_2D, level, GL_TEXTURE_INTENSITY_SIZE, &in);
    if (in)
        return GL_INTENSITY8;
    if (l)
        return a ? GL_LUMINANCE8_ALPHA8 : GL_LUMINANCE8;
    if (!r)
        return a ? GL_ALPHA8 : GL_RGBA8;
    return a ? GL_RGBA8 : GL_RGB8;
}

static bool faces_read(struct cs_context *c, struct cs_texture *cube,
                       const struct cs_emu_texture *e, struct faces *f)
{
    const struct cs_host *h = c->host;
    int base = cube->base_level >= 0 && cube->base_level < CS_MAX_LEVELS ? cube->base_level : 0;
    memset(f, 0, sizeof *f);
    f->size = cube->img[0][base].width;
    if (f->size <= 0 || f->size > 1 << 14)
        return false;
    size_t bytes = (size_t)f->size * (size_t)f->size * 4;
    for (int i = 0; i < 6; i++) {
        f->px[i] = malloc(bytes);
        if (!f->px[i] || !e->face_host[i]) {
            faces_free(f);
            return false;
        }
        h->glBindTexture(GL_TEXTURE_2D, e->face_host[i]);
        h->glGetTexImage(GL_TEXTURE_2D, base, GL_RGBA, GL_UNSIGNED_BYTE, f->px[i]);
        if (i == 0) {
            h->glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &f->min_filter);
            h->glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &f->mag_filter);
            f->base_format = base_format_of(h, base);
        }
    }
    f->linear = f->mag_filter != GL_NEAREST;
    /* GL 2.1, 6.1.4 (table 6.1): GetTexImage gives a luminance or intensity texel in R only
     * (G = B = 0); the maps are sampled as RGBA, so give it back its grey (and intensity its
     * alpha). */
    GLenum b = f->base_format;
    if (b == GL_LUMINANCE8 || b == GL_LUMINANCE8_ALPHA8 || b == GL_INTENSITY8) {
        for (int i = 0; i < 6; i++)
            for (size_t k = 0; k < bytes; k += 4) {
                f->px[i][k + 1] = f->px[i][k + 2] = f->px[i][k];
                if (b == GL_INTENSITY8)
                    f->px[i][k + 3] = f->px[i][k];
            }
    }
    return true;
}

/* ---------------------------------------------------------------------------------------- */
/* The cube, sampled on the CPU */

static int clampi(int i, int n) { return i < 0 ? 0 : i >= n ? n - 1 : i; }

/* Face selection for a run of nearby directions: the last face's region (src/core's half-spaces,
 * which agree with cs_cube_select_d everywhere but at the zero vector) is tried first, and the
 * full selection runs only when the direction has left it. */
struct face_cache {
    int face;
    struct cs_halfspace hs[4];
};

static int select_face(struct face_cache *fc, const double d[3], double *s, double *t)
{
    int f = fc->face;
    if (f < 0 || !cs_halfspace_contains_d(&fc->hs[0], d) || !cs_halfspace_contains_d(&fc->hs[1], d) ||
        !cs_halfspace_contains_d(&fc->hs[2], d) || !cs_halfspace_contains_d(&fc->hs[3], d) ||
        (d[0] == 0 && d[1] == 0 && d[2] == 0)) {
        f = cs_cube_select_d(d, s, t);
        fc->face = cs_cube_face_halfspaces(f, fc->hs) == 0 ? f : -1;
        return f;
    }
    /* EXT 3.8.10: "s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2", as s'/q', t'/q'. */
    double pq[3];
    cs_cube_face_projective_d(f, d, pq);
    *s = pq[0] / pq[2];
    *t = pq[1] / pq[2];
    return f;
}

/* EXT_texture_cube_map, 3.8.10: "Once the cube map face's 2D mipmap set and (s,t) is
 * determined, texture fetching and filtering proceeds like standard OpenGL 2D texturing"; the
 * filter is GL 1.2's 3.8.7 LINEAR (i0 = floor(u - 1/2), weights from the fraction) with the
 * indices clamped to the face, or NEAREST. */
static void cube_sample(const struct faces *f, struct face_cache *fc, const double d[3],
                        float out[4])
{
    double s, t;
    int face = select_face(fc, d, &s, &t);
    const unsigned char *p = f->px[face];
    int n = f->size;
    if (!f->linear) {
        const unsigned char *q = p + 4 * ((size_t)cs_texel_index_d(t, n) * (size_t)n +
                                          (size_t)cs_texel_index_d(s, n));
        for (int k = 0; k < 4; k++)
            out[k] = q[k];
        return;
    }
    double u = s * n - 0.5, v = t * n - 0.5;
    double fu = floor(u), fv = floor(v);
    float a = (float)(u - fu), b = (float)(v - fv);
    int i0 = clampi((int)fu, n), i1 = clampi((int)fu + 1, n);
    int j0 = clampi((int)fv, n), j1 = clampi((int)fv + 1, n);
    const unsigned char *r0 = p + 4 * (size_t)j0 * (size_t)n, *r1 = p + 4 * (size_t)j1 * (size_t)n;
    for (int k = 0; k < 4; k++) {
        float top = r0[4 * i0 + k] + a * (r0[4 * i1 + k] - r0[4 * i0 + k]);
        float bot = r1[4 * i0 + k] + a * (r1[4 * i1 + k] - r1[4 * i0 + k]);
        out[k] = top + b * (bot - top);
    }
}

/* Supersampling per map texel (CUBESHIM_FALLBACK_SS=k, default 1: one sample at the centre). */
static int supersample(void)
{
    const char *e = getenv("CUBESHIM_FALLBACK_SS");
    int v = e ? atoi(e) : 1;
    return v >= 1 && v <= 4 ? v : 1;
}

/* Rows [j0, j1) of one map's texels, RGBA8, from the cube.  Returns how many texel centres
 * are "used" (the share lookups can reach: the seed's "78%"). */
static size_t fill_rows(const struct faces *f, const struct fb_spec *spec, int map, int n,
                        int j0, int j1, unsigned char *out)
{
    int ss = supersample();
    float w = 1.0f / (float)(ss * ss);
    struct face_cache fc = { .face = -1 };
    size_t used = 0;
    for (int j = j0; j < j1; j++) {
        for (int i = 0; i < n; i++) {
            float acc[4] = { 0, 0, 0, 0 }, alpha = 0;
            bool mask = false, in = false;
            for (int sj = 0; sj < ss; sj++) {
                for (int si = 0; si < ss; si++) {
                    double x = 2.0 * (i + (si + 0.5) / ss) / n - 1.0;
                    double y = 2.0 * (j + (sj + 0.5) / ss) / n - 1.0;
                    double d[3];
                    float a = spec->texel(spec->user, map, n, x, y, d, &in), c4[4];
                    cube_sample(f, &fc, d, c4);
                    for (int k = 0; k < 4; k++)
                        acc[k] += c4[k];
                    if (a >= 0) {
                        mask = true;
                        alpha += a * 255.0f;
                    }
                }
            }
            if (ss != 1) {
                double d[3];
                spec->texel(spec->user, map, n, 2.0 * (i + 0.5) / n - 1, 2.0 * (j + 0.5) / n - 1,
                            d, &in);
            }
            used += in;
            unsigned char *o = out + 4 * ((size_t)j * (size_t)n + (size_t)i);
            for (int k = 0; k < 4; k++)
                o[k] = (unsigned char)lrintf(acc[k] * w);
            if (mask)
                o[3] = (unsigned char)lrintf(alpha * w);
        }
    }
    return used;
}

struct fill_job {
    const struct faces *f;
    const struct fb_spec *spec;
    int map, n, j0, j1;
    unsigned char *out;
    size_t used;
};

static void *fill_job_run(void *arg)
{
    struct fill_job *job = arg;
    job->used = fill_rows(job->f, job->spec, job->map, job->n, job->j0, job->j1, job->out);
    return NULL;
}

/* One map: its lower half of rows on a second thread when the machine has another core (the
 * build is pure CPU work on read-only faces; a sphere map seen through a turning texture
 * matrix is rebuilt every frame). */
static size_t fill_map(const struct faces *f, const struct fb_spec *spec, int map, int n,
                       unsigned char *out)
{
    static long cores;
    if (!cores)
        cores = sysconf(_SC_NPROCESSORS_ONLN);
    struct fill_job job = { f, spec, map, n, 0, n / 2, out, 0 };
    pthread_t helper;
    if (cores < 2 || n < 128 || pthread_create(&helper, NULL, fill_job_run, &job) != 0)
        return fill_rows(f, spec, map, n, 0, n, out);
    size_t used = fill_rows(f, spec, map, n, n / 2, n, out);
    pthread_join(helper, NULL);
    return used + job.used;
}

/* ---------------------------------------------------------------------------------------- */
/* Upload */

static bool mipmapped(GLint min_filter)
{
    return cs_min_filter_needs_mipmaps((unsigned)min_filter) != 0;
}

static void upload(struct cs_context *c, GLuint tex, const struct faces *f, bool keep_format,
                   int max_level, int n, const unsigned char *px)
{
    const struct cs_host *h = c->host;
    h->glBindTexture(GL_TEXTURE_2D, tex);
    h->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    h->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    h->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f->min_filter);
    h->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f->mag_filter);
    bool mip = mipmapped(f->min_filter);
    bool gen = mip && h->glGenerateMipmap && c->info.major >= 3;
    if (mip && !gen)
        h->glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    if (mip && max_level > 0)
        h->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, max_level);
    GLint fmt = keep_format ? (GLint)f->base_format : GL_RGBA8;
    h->glTexImage2D(GL_TEXTURE_2D, 0, fmt, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    if (gen)
        h->glGenerateMipmap(GL_TEXTURE_2D);
}

/* ---------------------------------------------------------------------------------------- */
/* The cache */

static unsigned total_builds;
static pthread_mutex_t builds_lock = PTHREAD_MUTEX_INITIALIZER;

unsigned fb_total_builds(void)
{
    pthread_mutex_lock(&builds_lock);
    unsigned n = total_builds;
    pthread_mutex_unlock(&builds_lock);
    return n;
}

static void maps_free(struct cs_context *c, void *derived)
{
    struct fb_maps *m = derived;
    if (!m)
        return;
    /* Host textures can only be deleted with a context of the share group current here. */
    if (c && cs_ctx() == c && m->ntex)
        c->host->glDeleteTextures(m->ntex, m->tex);
    free(m);
}

int fb_map_size(const struct cs_context *c, int face_size)
{
    int limit = c->info.max_texture_size > 0 ? c->info.max_texture_size : 2048;
    const char *e = getenv("CUBESHIM_FALLBACK_SIZE");
    int n = e ? atoi(e) : 0;
    if (n < 8) {
        n = 64;
        while (n < 2 * face_size && n < 2048)
            n *= 2;
    }
    return n > limit ? limit : n;
}

static bool fresh(const struct fb_maps *m, const struct cs_emu_texture *e,
                  const struct fb_spec *spec)
{
    if (!m->valid || m->serial != e->images_serial || m->kind != spec->kind ||
        m->ntex != spec->nmaps)
        return false;
    if (!spec->matrix)
        return true;
    return m->has_matrix && memcmp(m->matrix, spec->matrix, sizeof m->matrix) == 0;
}

static double now_ms(clockid_t clock)
{
    struct timespec ts;
    clock_gettime(clock, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static bool build(struct cs_context *c, struct cs_texture *cube, struct cs_emu_texture *e,
                  struct fb_maps *m, const struct fb_spec *spec)
{
    double t0 = now_ms(CLOCK_MONOTONIC), c0 = now_ms(CLOCK_PROCESS_CPUTIME_ID);
    struct pixel_store ps;
    struct faces f;
    store_save(c, &ps);
    bool ok = faces_read(c, cube, e, &f);
    int n = ok ? fb_map_size(c, f.size) : 0;
    unsigned char *px = ok ? malloc((size_t)n * (size_t)n * 4) : NULL;
    if (px) {
        if (m->ntex != spec->nmaps) {
            if (m->ntex)
                c->host->glDeleteTextures(m->ntex, m->tex);
            c->host->glGenTextures(spec->nmaps, m->tex);
            m->ntex = spec->nmaps;
        }
        for (int i = 0; i < spec->nmaps; i++) {
            size_t used = fill_map(&f, spec, i, n, px);
            if (i == 0)
                m->used_fraction = (double)used / ((double)n * n);
            upload(c, m->tex[i], &f, spec->keep_alpha, spec->max_level, n, px);
        }
    }
    free(px);
    faces_free(&f);
    store_restore(c, &ps);
    if (!px)
        return false;
    m->size = n;
    m->builds++;
    pthread_mutex_lock(&builds_lock);
    unsigned all = ++total_builds;
    pthread_mutex_unlock(&builds_lock);
    cs_log(2, "%s: built %d map%s of %dx%d for cube %u (build %u of this cube, %u in all); "
           "%.1f%% of the texels used; %.2f ms (%.2f ms of CPU)", spec->backend, spec->nmaps,
           spec->nmaps > 1 ? "s" : "", n, n, cube->name, m->builds, all,
           100.0 * m->used_fraction, now_ms(CLOCK_MONOTONIC) - t0,
           now_ms(CLOCK_PROCESS_CPUTIME_ID) - c0);
    return true;
}

static struct fb_maps *maps_get_locked(struct cs_context *c, struct cs_texture *cube,
                                       const struct fb_spec *spec)
{
    struct cs_emu_texture *e = cs_emu_texture(c, cube);
    if (!e)
        return NULL;
    struct fb_maps *m = e->derived;
    if (m && e->free_derived != maps_free)
        return NULL;                 /* another backend's maps: not ours to replace */
    if (!m) {
        m = calloc(1, sizeof *m);
        if (!m)
            return NULL;
        e->derived = m;
        e->free_derived = maps_free;
    }
    if (fresh(m, e, spec))
        return m;
    m->valid = false;
    m->kind = spec->kind;
    if (!build(c, cube, e, m, spec)) {
        cs_error_once("fallback-build", "%s: cannot resample cube map %u (out of memory or no "
                      "base level); it draws untextured", spec->backend, cube->name);
        return NULL;
    }
    m->serial = e->images_serial;
    m->has_matrix = spec->matrix != NULL;
    if (spec->matrix)
        memcpy(m->matrix, spec->matrix, sizeof m->matrix);
    m->valid = true;
    return m;
}

/* The share group's lock (recursive) keeps contexts that share the cube from building its maps
 * at once. */
struct fb_maps *fb_maps_get(struct cs_context *c, struct cs_texture *cube,
                            const struct fb_spec *spec)
{
    if (!cube)
        return NULL;
    pthread_mutex_lock(&c->share->lock);
    struct fb_maps *m = maps_get_locked(c, cube, spec);
    pthread_mutex_unlock(&c->share->lock);
    return m;
}

void fb_maps_invalidate(struct cs_context *c, struct cs_texture *cube)
{
    struct cs_emu_texture *e = cube ? cube->emu : NULL;
    if (!e)
        return;
    pthread_mutex_lock(&c->share->lock);
    if (e->derived && e->free_derived == maps_free)
        ((struct fb_maps *)e->derived)->valid = false;
    pthread_mutex_unlock(&c->share->lock);
}

/* ---------------------------------------------------------------------------------------- */
/* Vertices */

struct cs_emu_vertex *fb_scratch_copy(struct fb_scratch *s, const struct cs_emu_prims *g)
{
    if (g->n > s->cap) {
        size_t cap = g->n < 256 ? 256 : g->n + g->n / 2;
        struct cs_emu_vertex *v = realloc(s->v, cap * sizeof *v);
        if (!v)
            return NULL;
        s->v = v;
        s->cap = cap;
    }
    memcpy(s->v, g->v, g->n * sizeof *s->v);
    return s->v;
}

void fb_scratch_free(struct fb_scratch *s)
{
    free(s->v);
    s->v = NULL;
    s->cap = 0;
}

void fb_texgen_units(const struct cs_emu_plan *p, struct cs_emu_vertex *v, size_t n,
                     unsigned *attrs)
{
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (!(p->texgen_units & (1u << u)))
            continue;
        for (size_t i = 0; i < n; i++)
            cs_emu_texcoord(p, u, &v[i], v[i].tex[u]);
        *attrs |= CS_ATTR_TEX0 << u;
    }
}

bool fb_normalize(double d[3])
{
    double l = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(l > 0) || !isfinite(l)) {
        d[0] = d[1] = 0;
        d[2] = 1;
        return false;
    }
    for (int k = 0; k < 3; k++)
        d[k] /= l;
    return true;
}

/* ---------------------------------------------------------------------------------------- */
/* Texture environment and active unit */

static const GLenum env_names[15] = {
    GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA,
    GL_SRC0_RGB, GL_SRC1_RGB, GL_SRC2_RGB, GL_SRC0_ALPHA, GL_SRC1_ALPHA, GL_SRC2_ALPHA,
    GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB,
    GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA,
};

void fb_active_unit(struct cs_context *c, unsigned unit)
{
    if (c->info.multitexture)
        c->host->glActiveTexture(GL_TEXTURE0 + unit);
}

void fb_set_2d(struct cs_context *c, unsigned mask, bool on)
{
    if (!mask)
        return;
    GLint prev = fb_active_get(c);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (mask & (1u << u)) {
            fb_active_unit(c, u);
            (on ? c->host->glEnable : c->host->glDisable)(GL_TEXTURE_2D);
        }
    }
    fb_active_set(c, prev);
}

GLint fb_active_get(struct cs_context *c)
{
    GLint a = GL_TEXTURE0;
    if (c->info.multitexture)
        c->host->glGetIntegerv(GL_ACTIVE_TEXTURE, &a);
    return a;
}

void fb_active_set(struct cs_context *c, GLint texture_unit_enum)
{
    if (c->info.multitexture)
        c->host->glActiveTexture((GLenum)texture_unit_enum);
}

void fb_env_save(struct cs_context *c, unsigned unit, struct fb_env *e)
{
    const struct cs_host *h = c->host;
    GLint prev = fb_active_get(c);
    fb_active_unit(c, unit);
    for (int i = 0; i < 15; i++)
        h->glGetTexEnviv(GL_TEXTURE_ENV, env_names[i], &e->i[i]);
    h->glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &e->scale[0]);
    h->glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &e->scale[1]);
    h->glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, e->color);
    fb_active_set(c, prev);
}

void fb_env_restore(struct cs_context *c, unsigned unit, const struct fb_env *e)
{
    const struct cs_host *h = c->host;
    GLint prev = fb_active_get(c);
    fb_active_unit(c, unit);
    for (int i = 1; i < 15; i++)
        h->glTexEnvi(GL_TEXTURE_ENV, env_names[i], e->i[i]);
    h->glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, e->scale[0]);
    h->glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, e->scale[1]);
    h->glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, e->color);
    h->glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, e->i[0]);
    fb_active_set(c, prev);
}
