/* SPDX-License-Identifier: MIT */
/** \file spheremap.c — the seed's first fallback: each cube map resampled into one sphere map.
 *
 * Seed, Various Environment Mapping Approaches: "Sphere mapping is simple and directly supported
 * by OpenGL, but is view-dependent meaning that a different sphere map texture image is required
 * for each different eye position.  Additionally, sphere mapping is subject to unsightly
 * "speckle" artifacts at the glancing edges of sphere mapped objects."  And: "Sphere and
 * paraboloid maps uses only 78% of the actual texture resolution".
 *
 * The map: texel (s, t) holds the cube sampled at T (r, 1), where r is the eye-space reflection
 * vector that GL's SPHERE_MAP texgen turns into (s, t) and T the unit's texture matrix.  GL 1.3,
 * 2.10.4: "let m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2).  Then the value assigned to an s coordinate
 * ... is s = rx/m + 1/2; ... t = ry/m + 1/2."  Inverted: with x = 2s - 1, y = 2t - 1 inside the
 * unit disk and z = sqrt(1 - x^2 - y^2) (the normal of the mirror sphere seen head-on),
 * r = (2zx, 2zy, 2z^2 - 1).  The map is view-dependent through T (the spec's application note:
 * "load the inverse of the affine portion of M into the texture matrix"), so it is keyed by the
 * cube's images and by T, and rebuilt when either changes.
 *
 * Per vertex: with REFLECTION_MAP on S, T and R the host's own SPHERE_MAP texgen gives exactly
 * the map coordinates of the same eye-space reflection vector (period-correct and free).  With
 * NORMAL_MAP, other mixes, or the program's own (s, t, r), the layer computes the vector (back
 * before the texture matrix, which the map holds) and its sphere-map (s, t) per vertex.  Either way the coordinates are
 * interpolated linearly across the primitive, which is what makes the seed's speckle where a
 * primitive's reflection vectors straddle the rim (r near (0, 0, -1)); it is not corrected.
 *
 * One sphere map per cube object: two units sampling one cube through different texture
 * matrices in the same draw both get the map of the last one.
 */
#include "fallback_maps.h"

#include "cs_core.h"

#include <math.h>
#include <stdlib.h>

struct sm_context {
    struct fb_scratch scratch;
};

/* ---------------------------------------------------------------------------------------- */
/* The map */

static float sphere_texel(const void *user, int map, int n, double x, double y, double d[3],
                          bool *used)
{
    const double *m = user;           /* the texture matrix */
    double rho2 = x * x + y * y, r[4] = { 0, 0, -1, 1 };
    *used = rho2 <= 1.0;
    /* Outside the disk: the rim's direction, so filtering at the rim stays continuous (every
     * point of the rim stands for r = (0, 0, -1)). */
    if (rho2 < 1.0) {
        double z = sqrt(1.0 - rho2);
        r[0] = 2 * z * x;
        r[1] = 2 * z * y;
        r[2] = 2 * z * z - 1;
    }
    double o[4];
    /* GL 1.3, 2.10.2: the texture matrix applies to (s, t, r, q); texgen leaves q = 1. */
    cs_mat4_transform_d(m, r, o);
    d[0] = o[0];
    d[1] = o[1];
    d[2] = o[2];
    return -1.0f;                    /* keep the cube's alpha */
}

static struct fb_maps *sphere_map(struct cs_context *c, const struct cs_emu_unit_plan *up)
{
    double m[16];
    for (int i = 0; i < 16; i++)
        m[i] = up->tex_matrix[i];
    const struct fb_spec spec = {
        .kind = FB_KIND_SPHERE, .nmaps = 1, .texel = sphere_texel, .user = m,
        .matrix = up->tex_matrix, .keep_alpha = true,
        .backend = "spheremap",
    };
    return fb_maps_get(c, up->cube, &spec);
}

/* ---------------------------------------------------------------------------------------- */
/* Coordinates */

/* The host's SPHERE_MAP gives the map's (s, t) when S, T, R are all REFLECTION_MAP and q is 1
 * (the 2D lookup divides by q). */
static bool host_texgen_fits(const struct cs_emu_unit_plan *up, unsigned u,
                             const struct cs_emu_vertex *v, size_t n)
{
    if ((up->gen_enabled & 7u) != 7u)
        return false;
    for (int k = 0; k < 3; k++)
        if (up->gen_mode[k] != GL_REFLECTION_MAP)
            return false;
    if (up->gen_enabled & 8u)
        return false;                 /* a generated q: the host's would be off */
    for (size_t i = 0; i < n; i++)
        if (v[i].tex[u][3] != 1.0f)
            return false;
    return true;
}

/* The sphere-map (s, t) of each vertex's direction before the texture matrix: the map holds
 * the cube at T (r, 1), so the coordinates the layer computes through T (cs_emu_texcoord) are
 * taken back through T^-1 (src/core's inverse; a singular T leaves them as they are). */
static void sphere_coords(const struct cs_emu_plan *p, unsigned u, struct cs_emu_vertex *w,
                          size_t n)
{
    double tm[16], inv[16];
    for (int i = 0; i < 16; i++)
        tm[i] = p->unit[u].tex_matrix[i];
    cs_mat4_inverse_d(tm, inv);
    for (size_t i = 0; i < n; i++) {
        GLfloat tc[4];
        cs_emu_texcoord(p, u, &w[i], tc);
        double post[4] = { tc[0], tc[1], tc[2], tc[3] }, d[4], s = 0.5, t = 0.5;
        cs_mat4_transform_d(inv, post, d);
        if (fb_normalize(d))
            cs_texgen_sphere_map_d(d, &s, &t);
        w[i].tex[u][0] = (GLfloat)s;
        w[i].tex[u][1] = (GLfloat)t;
        w[i].tex[u][2] = 0.0f;
        w[i].tex[u][3] = 1.0f;
    }
}

/* ---------------------------------------------------------------------------------------- */
/* Host texgen around the draw (the front end left it off on cube units) */

struct host_gen {
    GLint mode[2];
};

static void host_gen_on(struct cs_context *c, unsigned mask, struct host_gen saved[])
{
    const struct cs_host *h = c->host;
    GLint prev = fb_active_get(c);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (!(mask & (1u << u)))
            continue;
        fb_active_unit(c, u);
        h->glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &saved[u].mode[0]);
        h->glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &saved[u].mode[1]);
        h->glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        h->glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
        h->glEnable(GL_TEXTURE_GEN_S);
        h->glEnable(GL_TEXTURE_GEN_T);
    }
    fb_active_set(c, prev);
}

static void host_gen_off(struct cs_context *c, unsigned mask, const struct host_gen saved[])
{
    const struct cs_host *h = c->host;
    GLint prev = fb_active_get(c);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (!(mask & (1u << u)))
            continue;
        fb_active_unit(c, u);
        h->glDisable(GL_TEXTURE_GEN_S);
        h->glDisable(GL_TEXTURE_GEN_T);
        h->glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, saved[u].mode[0]);
        h->glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, saved[u].mode[1]);
    }
    fb_active_set(c, prev);
}

/* ---------------------------------------------------------------------------------------- */
/* The backend */

static struct sm_context *sm(struct cs_context *c)
{
    void **slot = cs_emu_backend_data(c);
    if (!*slot)
        *slot = calloc(1, sizeof(struct sm_context));
    return *slot;
}

static void sm_draw(struct cs_context *c, const struct cs_emu_plan *p, const struct cs_emu_prims *g)
{
    struct sm_context *b = sm(c);
    struct fb_maps *maps[CS_EMU_UNITS] = { 0 };
    unsigned host_gen = 0, cpu = 0, failed = 0, attrs = g->attrs;
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        if (!(p->cube_units & (1u << u)))
            continue;
        maps[u] = sphere_map(c, &p->unit[u]);
        if (!maps[u])
            failed |= 1u << u;
        else if (host_texgen_fits(&p->unit[u], u, g->v, g->n))
            host_gen |= 1u << u;
        else
            cpu |= 1u << u;
    }
    const struct cs_emu_vertex *v = g->v;
    if (cpu || p->texgen_units) {
        struct cs_emu_vertex *w = b ? fb_scratch_copy(&b->scratch, g) : NULL;
        if (!w) {
            cs_error_once("oom-spheremap", "spheremap: out of memory; a draw was dropped");
            return;
        }
        fb_texgen_units(p, w, g->n, &attrs);
        for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
            if (cpu & (1u << u)) {
                sphere_coords(p, u, w, g->n);
                attrs |= CS_ATTR_TEX0 << u;
            }
        }
        v = w;
    }
    struct host_gen saved[CS_EMU_UNITS];
    cs_emu_host_begin(c, p);
    for (unsigned u = 0; u < CS_EMU_UNITS; u++)
        if (maps[u])
            cs_emu_host_bind(c, u, maps[u]->tex[0]);
    fb_set_2d(c, failed, false);
    host_gen_on(c, host_gen, saved);
    cs_emu_emit(c, g->mode, v, g->n, attrs);
    host_gen_off(c, host_gen, saved);
    fb_set_2d(c, failed, true);
    cs_emu_host_end(c, p);
}

static void sm_detach(struct cs_context *c)
{
    void **slot = cs_emu_backend_data(c);
    struct sm_context *b = *slot;
    if (b) {
        fb_scratch_free(&b->scratch);
        free(b);
        *slot = NULL;
    }
}

static const struct cs_emu_backend sm_emu_backend = {
    .draw = sm_draw,
    .cube_changed = fb_maps_invalidate,
    .detach = sm_detach,
};

static void sm_attach(struct cs_context *c)
{
    cs_emu_attach(c, &sm_emu_backend);
}

const struct cs_backend cs_backend_spheremap = {
    .name = "spheremap",
    .emulates = true,
    .usable = cs_emu_usable,
    .attach = sm_attach,
    .detach = cs_emu_detach,
};
