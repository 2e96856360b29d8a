/* SPDX-License-Identifier: MIT */
/** \file paraboloid.c — the seed's second fallback: each cube map resampled into two paraboloid
 * maps (Heidrich & Seidel), drawn in two passes or with two texture units.
 *
 * Seed, Various Environment Mapping Approaches: "Dual paraboloid mapping overcome these
 * limitations, but is more expensive because it requires two texture units or two rendering
 * passes.  Dual paraboloid mapping also requires involved texture coordinate generation math
 * (unless a special OpenGL texgen reflection extension is supported)."
 *
 * The maps parametrize the cube direction d itself (after the texture matrix), so unlike the
 * sphere map they do not depend on the view and are rebuilt only when the faces change.  For a
 * unit d, the front map holds d with dz >= 0 at p = (dx, dy) / (1 + dz), the back map d with
 * dz <= 0 at p = (dx, dy) / (1 - dz); both hemispheres fill the disk |p| <= 1.  A map covers
 * the square |px|, |py| <= R, a little larger than the disk (see map_radius); every texel holds
 * the cube at the direction of its p (beyond the rim, the other hemisphere: filtering across the
 * rim stays continuous) and alpha = 1 up to a texel and a half past the rim, 0 beyond.  The
 * alpha is the hemisphere mask, so the maps carry the cube's colour only (an RGBA cube's alpha
 * is not reproduced, an ALPHA-only cube not at all).
 *
 * Per vertex the layer computes d (texgen and the texture matrix, cs_emu_texcoord) and sends
 * the projective coordinates (s, t, q) = ((dx/R + w)/2, (dy/R + w)/2, w) with w = |d| + dz
 * (front) or |d| - dz (back): the host's per-fragment division gives s = (px/R + 1)/2, the map's
 * own coordinate, as NV_texgen_reflection programs arranged with the texture matrix.  d is left
 * as the program made it, so the numerators interpolate to exactly the direction the host's cube
 * map would see; the error is in w, where the host interpolates |d| between vertices instead of
 * taking |d| of the interpolated d (nothing for unit vectors on a fine mesh; a primitive whose
 * vertices point 90 degrees apart, a sky box of six 4-vertex quads, is visibly distorted).
 *
 * Two units (single pass), when the cube unit u has a free unit u+1 beside it and its texture
 * environment is MODULATE, REPLACE, DECAL, ADD or BLEND (on unit 0; REPLACE or DECAL elsewhere):
 * unit u takes the front map and chooses, per fragment, between its texel and unit u+1's back
 * texel by the front map's alpha (COMBINE INTERPOLATE with unit u+1's texel, GL 1.4's crossbar);
 * unit u+1 then applies the program's environment to that colour with the primary colour.
 * Otherwise two passes per cube unit (2^k for k cube units): each pass binds one hemisphere's
 * map, the environment puts the map's alpha into the fragment's alpha (times the program's
 * alpha when blending or alpha testing uses it), and the alpha test discards fragments outside
 * the hemisphere.  The masks overlap at the rim, so nothing is left uncovered; the program's
 * depth function is kept (with LESS the second pass loses the overlap, with LEQUAL it redraws
 * it with the same colour).  With the program's blending, the overlap is blended twice unless
 * the depth test is LESS, the first pass's one-texel ramp of its mask blends with part of the
 * program's alpha (and, by depth, keeps the second pass out there), and two
 * passes reorder the primitives (self-overlapping translucent geometry composites differently);
 * the two-unit variant has none of this, and is chosen whenever it can run.
 * CUBESHIM_PARABOLOID=passes|units forces one variant where both can run (tests, benchmarks).
 */
#include "fallback_maps.h"

#include "cs_core.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct pb_context {
    struct fb_scratch scratch;
    GLfloat (*hemi)[2][4];          /* per vertex and cube unit: front and back coordinates */
    size_t hemi_cap;
};

/* ---------------------------------------------------------------------------------------- */
/* The maps */

/* The mask reaches PB_OVERLAP texels past the rim, so where one map's mask ramps down (between
 * texel centres) the other's is exactly 1.  Beyond it, a band of texels with alpha 0 up to the
 * square's border: coordinates far outside the disk (a direction near the other map's pole)
 * clamp to that border, so they read alpha 0.  Two texels of it, or for a mipmapped cube
 * 2^(PB_MIP_LEVELS + 1) + 1, so that the border texels of every level the maps keep (box-filtered
 * down) are still 0: the price is a larger square around the disk (fewer texels used). */
#define PB_OVERLAP 1.5
#define PB_MIP_LEVELS 2

static double zero_band(bool mip) { return mip ? (1 << (PB_MIP_LEVELS + 1)) + 1 : 2; }

/* R, the half side of the square in paraboloid coordinates: texel t = 2R/n, and the border
 * centres (R - t/2) must lie beyond the band: R - 1 >= (PB_OVERLAP + band) t. */
static double map_radius(int n, bool mip)
{
    double k = 2 * (PB_OVERLAP + zero_band(mip));
    return n > 4 * k ? (double)n / (n - k) : 2.0;
}

static float paraboloid_texel(const void *user, int map, int n, double x, double y,
                              double d[3], bool *used)
{
    bool mip = *(const bool *)user;
    double r = map_radius(n, mip), px = x * r, py = y * r, p2 = px * px + py * py;
    double k = 1.0 / (1.0 + p2), edge = 1.0 + PB_OVERLAP * 2 * r / n;
    /* Inverse of p = (dx, dy) / (1 + dz) for unit d: dz = (1 - |p|^2) / (1 + |p|^2),
     * (dx, dy) = 2 p / (1 + |p|^2); the back map mirrors z. */
    d[0] = 2 * px * k;
    d[1] = 2 * py * k;
    d[2] = (1 - p2) * k * (map == 0 ? 1 : -1);
    *used = p2 <= 1.0;
    return p2 <= edge * edge ? 1.0f : 0.0f;
}

static bool cube_mipmapped(const struct cs_texture *cube)
{
    return cs_min_filter_needs_mipmaps(cube->min_filter) != 0;
}

static struct fb_maps *paraboloid_maps(struct cs_context *c, struct cs_texture *cube)
{
    bool mip = cube_mipmapped(cube);
    const struct fb_spec spec = {
        .kind = FB_KIND_PARABOLOID, .nmaps = 2, .texel = paraboloid_texel, .user = &mip,
        .matrix = NULL, .keep_alpha = false, .max_level = PB_MIP_LEVELS, .backend = "paraboloid",
    };
    return fb_maps_get(c, cube, &spec);
}

/* ---------------------------------------------------------------------------------------- */
/* Coordinates */

static void hemi_coord(const double d[3], double len, double r, int back, GLfloat out[4])
{
    double w = len + (back ? -d[2] : d[2]);
    if (w < 1e-6 * len)
        w = 1e-6 * len;              /* d = -+Z: the pole of the other map, far outside */
    out[0] = (GLfloat)((d[0] / r + w) * 0.5);
    out[1] = (GLfloat)((d[1] / r + w) * 0.5);
    out[2] = 0.0f;
    out[3] = (GLfloat)w;
}

/* Both hemispheres' coordinates of unit u at every vertex into hc[i][0..1]; *need gets bit 0 if
 * some vertex faces front (dz >= 0), bit 1 if some faces back.  A pass whose hemisphere no
 * vertex reaches can be skipped: the interpolated direction of such a primitive stays in the
 * other hemisphere, which that map's disk then covers whole. */
static void hemi_coords(const struct cs_emu_plan *p, unsigned u, const struct cs_emu_vertex *v,
                        size_t n, double r, GLfloat (*hc)[2][4], size_t stride, unsigned *need)
{
    *need = 0;
    for (size_t i = 0; i < n; i++) {
        GLfloat tc[4];
        cs_emu_texcoord(p, u, &v[i], tc);
        double d[3] = { tc[0], tc[1], tc[2] };
        double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(len > 0) || !isfinite(len)) {
            d[0] = d[1] = 0;
            d[2] = len = 1;
        }
        *need |= d[2] >= 0 ? 1u : 2u;
        hemi_coord(d, len, r, 0, hc[i * stride][0]);
        hemi_coord(d, len, r, 1, hc[i * stride][1]);
    }
}

static GLfloat (*hemi_buffer(struct pb_context *b, size_t n))[2][4]
{
    if (n > b->hemi_cap) {
        size_t cap = n < 1024 ? 1024 : n + n / 2;
        void *h = realloc(b->hemi, cap * sizeof *b->hemi);
        if (!h)
            return NULL;
        b->hemi = h;
        b->hemi_cap = cap;
    }
    return b->hemi;
}

/* ---------------------------------------------------------------------------------------- */
/* Texture environment */

static void env_i(const struct cs_host *h, GLenum pname, GLint v)
{
    h->glTexEnvi(GL_TEXTURE_ENV, pname, v);
}

static void combine_rgb(const struct cs_host *h, GLenum fn, GLenum s0, GLenum s1, GLenum s2,
                        GLenum op2)
{
    env_i(h, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    env_i(h, GL_COMBINE_RGB, (GLint)fn);
    env_i(h, GL_SRC0_RGB, (GLint)s0);
    env_i(h, GL_SRC1_RGB, (GLint)s1);
    env_i(h, GL_SRC2_RGB, (GLint)s2);
    env_i(h, GL_OPERAND0_RGB, GL_SRC_COLOR);
    env_i(h, GL_OPERAND1_RGB, GL_SRC_COLOR);
    env_i(h, GL_OPERAND2_RGB, (GLint)op2);
    h->glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
}

static void combine_alpha(const struct cs_host *h, GLenum fn, GLenum s0, GLenum s1, GLfloat scale)
{
    env_i(h, GL_COMBINE_ALPHA, (GLint)fn);
    env_i(h, GL_SRC0_ALPHA, (GLint)s0);
    env_i(h, GL_SRC1_ALPHA, (GLint)s1);
    env_i(h, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    env_i(h, GL_OPERAND1_ALPHA, GL_SRC_ALPHA);
    h->glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, scale);
}

/* The program's environment `mode` applied to the colour `tex` (the map's texel) and the
 * incoming colour `prev`, as a COMBINE function.  The maps carry no cube alpha, so the cube
 * counts as an RGB texture: DECAL is REPLACE (GL 1.3, table 3.22 with At = 1).  COMBINE keeps
 * the program's own RGB function.  Returns false for a mode this cannot express. */
static bool program_env_rgb(const struct cs_host *h, GLint mode, GLenum tex, GLenum prev)
{
    switch (mode) {
    case GL_MODULATE:
        combine_rgb(h, GL_MODULATE, tex, prev, GL_CONSTANT, GL_SRC_COLOR);
        return true;
    case GL_REPLACE:
    case GL_DECAL:
        combine_rgb(h, GL_REPLACE, tex, prev, GL_CONSTANT, GL_SRC_COLOR);
        return true;
    case GL_ADD:
        combine_rgb(h, GL_ADD, tex, prev, GL_CONSTANT, GL_SRC_COLOR);
        return true;
    case GL_BLEND:         /* Cv = Cf (1 - Ct) + Cc Ct */
        combine_rgb(h, GL_INTERPOLATE, GL_CONSTANT, prev, tex, GL_SRC_COLOR);
        return true;
    case GL_COMBINE:
        return true;
    default:
        return false;
    }
}

/* ---------------------------------------------------------------------------------------- */
/* Two passes */

struct alpha_state {
    GLboolean enabled;
    GLint func;
    GLfloat ref;
};

/* The hemisphere test.  When nothing uses the program's alpha, the fragment's alpha is the mask
 * alone and the test is "> 1/2", a clean cut.  Otherwise it is the mask times the program's
 * alpha: "> 0" outside the program's own test, and combined with it, "GREATER ref" (and GEQUAL
 * with ref > 0) still means what it meant where the mask is 1 and rejects where it is 0.  Other
 * functions cannot be combined with it. */
static void alpha_test_on(struct cs_context *c, const struct alpha_state *prog, bool keep_alpha)
{
    const struct cs_host *h = c->host;
    GLenum func = GL_GREATER;
    GLfloat ref = keep_alpha ? 0.0f : 0.5f;
    if (keep_alpha && prog->enabled && prog->func != GL_ALWAYS) {
        if (prog->func == GL_NEVER) {
            func = GL_NEVER;
        } else if (prog->func == GL_GREATER || (prog->func == GL_GEQUAL && prog->ref > 0)) {
            func = (GLenum)prog->func;
            ref = prog->ref > 0 ? prog->ref : 0.0f;
        } else {
            char b[16];
            cs_error_once("paraboloid-alpha", "paraboloid: the program's alpha test (%s) is "
                          "replaced by the hemisphere test in two-pass drawing",
                          cs_enum_name((GLenum)prog->func, b));
        }
    }
    h->glEnable(GL_ALPHA_TEST);
    h->glAlphaFunc(func, ref);
}

static void alpha_test_restore(struct cs_context *c, const struct alpha_state *prog)
{
    const struct cs_host *h = c->host;
    h->glAlphaFunc((GLenum)prog->func, prog->ref);
    if (!prog->enabled)
        h->glDisable(GL_ALPHA_TEST);
}

/* Each cube unit's environment for the passes: the program's RGB function, and for alpha
 * either the mask times the incoming alpha, or (the first cube unit, when nothing uses the
 * program's alpha) the mask made nearly a step: GL 1.3, 3.8.13's ADD_SIGNED of the mask with
 * itself, times ALPHA_SCALE 4, is 8m - 2 clamped, 0 up to m = 1/4 and 1 from m = 3/8, so the
 * colour buffer gets alpha 1 where the program's would be (and the test "> 1/2" cuts at
 * m = 5/16, inside the other map's full mask). */
static void passes_env(struct cs_context *c, unsigned units, const struct fb_env env[],
                       bool keep_alpha)
{
    const struct cs_host *h = c->host;
    bool first = true;
    GLint prev = fb_active_get(c);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (!(units & (1u << u)))
            continue;
        fb_active_unit(c, u);
        if (!program_env_rgb(h, env[u].i[0], GL_TEXTURE, GL_PREVIOUS)) {
            char b[16];
            cs_error_once("paraboloid-env", "paraboloid: texture environment %s on a cube unit "
                          "is drawn as MODULATE", cs_enum_name((GLenum)env[u].i[0], b));
            program_env_rgb(h, GL_MODULATE, GL_TEXTURE, GL_PREVIOUS);
        }
        env_i(h, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        if (first && !keep_alpha)
            combine_alpha(h, GL_ADD_SIGNED, GL_TEXTURE, GL_TEXTURE, 4.0f);
        else
            combine_alpha(h, GL_MODULATE, GL_TEXTURE, GL_PREVIOUS, 1.0f);
        first = false;
    }
    fb_active_set(c, prev);
}

static void draw_passes(struct cs_context *c, const struct cs_emu_plan *p,
                        const struct cs_emu_prims *g, struct cs_emu_vertex *w, unsigned attrs,
                        struct fb_maps *maps[], unsigned units, const unsigned need[],
                        GLfloat (*hc)[2][4], unsigned k)
{
    const struct cs_host *h = c->host;
    struct fb_env env[CS_EMU_UNITS];
    struct alpha_state at;
    at.enabled = h->glIsEnabled(GL_ALPHA_TEST);
    h->glGetIntegerv(GL_ALPHA_TEST_FUNC, &at.func);
    h->glGetFloatv(GL_ALPHA_TEST_REF, &at.ref);
    bool keep_alpha = at.enabled || h->glIsEnabled(GL_BLEND);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++)
        if (units & (1u << u))
            fb_env_save(c, u, &env[u]);
    passes_env(c, units, env, keep_alpha);
    alpha_test_on(c, &at, keep_alpha);
    for (unsigned pass = 0; pass < 1u << k; pass++) {
        unsigned slot = 0, skip = 0;
        for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
            if (!(units & (1u << u)))
                continue;
            unsigned hemi = (pass >> slot) & 1u;
            skip |= !(need[u] & (1u << hemi));
            cs_emu_host_bind(c, u, maps[u]->tex[hemi]);
            for (size_t i = 0; i < g->n; i++)
                memcpy(w[i].tex[u], hc[i * k + slot][hemi], sizeof w[i].tex[u]);
            slot++;
        }
        if (!skip)
            cs_emu_emit(c, g->mode, w, g->n, attrs);
    }
    alpha_test_restore(c, &at);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++)
        if (units & (1u << u))
            fb_env_restore(c, u, &env[u]);
}

/* ---------------------------------------------------------------------------------------- */
/* Two units */

/* What the spare unit had, restored exactly. */
struct spare_state {
    struct fb_env env;
    GLboolean tex2d, gen[4];
    GLint binding, matrix_mode;
    GLfloat matrix[16], current[4];
};

static const GLenum gen_caps[4] = {
    GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q,
};

static void spare_save(struct cs_context *c, unsigned v, struct spare_state *s)
{
    const struct cs_host *h = c->host;
    GLint prev = fb_active_get(c);
    fb_env_save(c, v, &s->env);
    fb_active_unit(c, v);
    s->tex2d = h->glIsEnabled(GL_TEXTURE_2D);
    for (int k = 0; k < 4; k++)
        s->gen[k] = h->glIsEnabled(gen_caps[k]);
    h->glGetIntegerv(GL_TEXTURE_BINDING_2D, &s->binding);
    h->glGetIntegerv(GL_MATRIX_MODE, &s->matrix_mode);
    h->glGetFloatv(GL_TEXTURE_MATRIX, s->matrix);
    h->glGetFloatv(GL_CURRENT_TEXTURE_COORDS, s->current);
    fb_active_set(c, prev);
}

static void spare_restore(struct cs_context *c, unsigned v, const struct spare_state *s)
{
    const struct cs_host *h = c->host;
    GLint prev = fb_active_get(c);
    fb_env_restore(c, v, &s->env);
    fb_active_unit(c, v);
    h->glMatrixMode(GL_TEXTURE);
    h->glLoadMatrixf(s->matrix);
    h->glMatrixMode((GLenum)s->matrix_mode);
    for (int k = 0; k < 4; k++)
        if (s->gen[k])
            h->glEnable(gen_caps[k]);
    h->glBindTexture(GL_TEXTURE_2D, (GLuint)s->binding);
    if (!s->tex2d)
        h->glDisable(GL_TEXTURE_2D);
    h->glMultiTexCoord4fv(GL_TEXTURE0 + v, s->current);
    fb_active_set(c, prev);
}

/* Unit v: the back map, plain 2D, and the program's environment of unit u applied to the
 * chosen texel (PREVIOUS) with the primary colour; unit u: front or back by the front alpha. */
static void units_setup(struct cs_context *c, unsigned u, unsigned v, const struct fb_env *eu,
                        GLuint front, GLuint back)
{
    const struct cs_host *h = c->host;
    GLint prev = fb_active_get(c), mode = GL_MODELVIEW;
    h->glGetIntegerv(GL_MATRIX_MODE, &mode);
    fb_active_unit(c, v);
    h->glEnable(GL_TEXTURE_2D);
    for (int k = 0; k < 4; k++)
        h->glDisable(gen_caps[k]);
    h->glBindTexture(GL_TEXTURE_2D, back);
    h->glMatrixMode(GL_TEXTURE);
    h->glLoadIdentity();
    h->glMatrixMode((GLenum)mode);
    program_env_rgb(h, eu->i[0], GL_PREVIOUS, GL_PRIMARY_COLOR);
    combine_alpha(h, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, 1.0f);
    h->glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, eu->color);
    fb_active_set(c, prev);
    cs_emu_host_bind(c, u, front);
    prev = fb_active_get(c);
    fb_active_unit(c, u);
    combine_rgb(h, GL_INTERPOLATE, GL_TEXTURE, GL_TEXTURE0 + v, GL_TEXTURE, GL_SRC_ALPHA);
    combine_alpha(h, GL_REPLACE, GL_PREVIOUS, GL_PREVIOUS, 1.0f);
    fb_active_set(c, prev);
}

static void draw_units(struct cs_context *c, const struct cs_emu_prims *g,
                       struct cs_emu_vertex *w, unsigned attrs, unsigned u,
                       const struct fb_maps *m, GLfloat (*hc)[2][4])
{
    unsigned v = u + 1;
    struct fb_env eu;
    struct spare_state spare;
    fb_env_save(c, u, &eu);
    spare_save(c, v, &spare);
    units_setup(c, u, v, &eu, m->tex[0], m->tex[1]);
    for (size_t i = 0; i < g->n; i++) {
        memcpy(w[i].tex[u], hc[i][0], sizeof w[i].tex[u]);
        memcpy(w[i].tex[v], hc[i][1], sizeof w[i].tex[v]);
    }
    cs_emu_emit(c, g->mode, w, g->n, attrs | (CS_ATTR_TEX0 << u) | (CS_ATTR_TEX0 << v));
    spare_restore(c, v, &spare);
    fb_env_restore(c, u, &eu);
}

/* ---------------------------------------------------------------------------------------- */
/* Which variant */

static int forced_variant(void)
{
    const char *e = getenv("CUBESHIM_PARABOLOID");
    return e && strcmp(e, "passes") == 0 ? 1 : e && strcmp(e, "units") == 0 ? 2 : 0;
}

/* Two units need: one cube unit u, unit u+1 on the host with nothing of the program's on it,
 * the crossbar (GL 1.4), and an environment unit u+1 can reproduce (see the file comment). */
static bool units_fit(struct cs_context *c, const struct cs_emu_plan *p, unsigned units)
{
    if (forced_variant() == 1 || (units & (units - 1)) != 0)
        return false;
    unsigned u = (unsigned)__builtin_ctz(units), v = u + 1;
    if (v >= CS_EMU_UNITS || (int)v >= c->info.ff_units || v >= c->st.nunits ||
        c->info.major * 10 + c->info.minor < 14)
        return false;
    if (p->unit[v].kind != CS_UNIT_HOST || c->st.unit[v].enabled)
        return false;
    GLint mode = GL_MODULATE, prev = fb_active_get(c);
    fb_active_unit(c, u);
    c->host->glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    fb_active_set(c, prev);
    if (mode == GL_REPLACE || mode == GL_DECAL)
        return true;
    return u == 0 && (mode == GL_MODULATE || mode == GL_ADD || mode == GL_BLEND);
}

/* ---------------------------------------------------------------------------------------- */
/* The backend */

static struct pb_context *pb(struct cs_context *c)
{
    void **slot = cs_emu_backend_data(c);
    if (!*slot)
        *slot = calloc(1, sizeof(struct pb_context));
    return *slot;
}

static void pb_draw(struct cs_context *c, const struct cs_emu_plan *p, const struct cs_emu_prims *g)
{
    struct pb_context *b = pb(c);
    struct fb_maps *maps[CS_EMU_UNITS] = { 0 };
    unsigned units = 0, failed = 0, k = 0, attrs = g->attrs, need[CS_EMU_UNITS] = { 0 };
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (!(p->cube_units & (1u << u)))
            continue;
        maps[u] = paraboloid_maps(c, p->unit[u].cube);
        if (maps[u]) {
            units |= 1u << u;
            k++;
        } else {
            failed |= 1u << u;
        }
    }
    struct cs_emu_vertex *w = b ? fb_scratch_copy(&b->scratch, g) : NULL;
    GLfloat (*hc)[2][4] = w ? hemi_buffer(b, g->n * (k ? k : 1)) : NULL;
    if (!hc) {
        cs_error_once("oom-paraboloid", "paraboloid: out of memory; a draw was dropped");
        return;
    }
    fb_texgen_units(p, w, g->n, &attrs);
    unsigned slot = 0;
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (units & (1u << u)) {
            hemi_coords(p, u, g->v, g->n, map_radius(maps[u]->size, cube_mipmapped(p->unit[u].cube)),
                        hc + slot++, k, &need[u]);
            attrs |= CS_ATTR_TEX0 << u;
        }
    }
    bool two_units = units && units_fit(c, p, units);
    cs_emu_host_begin(c, p);
    fb_set_2d(c, failed, false);
    if (!units) {
        cs_emu_emit(c, g->mode, w, g->n, attrs);
    } else if (two_units) {
        unsigned u = (unsigned)__builtin_ctz(units);
        draw_units(c, g, w, attrs, u, maps[u], hc);
    } else {
        draw_passes(c, p, g, w, attrs, maps, units, need, hc, k);
    }
    fb_set_2d(c, failed, true);
    cs_emu_host_end(c, p);
}

static void pb_detach(struct cs_context *c)
{
    void **slot = cs_emu_backend_data(c);
    struct pb_context *b = *slot;
    if (b) {
        fb_scratch_free(&b->scratch);
        free(b->hemi);
        free(b);
        *slot = NULL;
    }
}

static const struct cs_emu_backend pb_emu_backend = {
    .draw = pb_draw,
    .cube_changed = fb_maps_invalidate,
    .detach = pb_detach,
};

static void pb_attach(struct cs_context *c)
{
    cs_emu_attach(c, &pb_emu_backend);
}

const struct cs_backend cs_backend_paraboloid = {
    .name = "paraboloid",
    .emulates = true,
    .usable = cs_emu_usable,
    .attach = pb_attach,
    .detach = cs_emu_detach,
};
