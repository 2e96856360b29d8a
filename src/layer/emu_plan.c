/* SPDX-License-Identifier: MIT */
/** \file emu_plan.c — what a draw needs from the layer, the per-vertex cube coordinates, and the host set-up for drawing them.
 *
 * The plan is built at each draw from the shadow state, by the spec's rules in src/core: the
 * enable priority cube > 3D > 2D > 1D, cube (and mipmap cube) completeness, the texgen modes.
 * When no unit needs the layer the answer is known from two counters (the context's shadow
 * serial and the share group's generation) without looking at anything else and without
 * asking the host: such a draw goes to the host untouched.  Otherwise the host's current
 * matrices and texgen planes are read with queries, and cs_emu_texcoord computes texgen and
 * the texture matrix on the CPU in double precision, as the spec defines them.
 */
#include "emu_internal.h"

#include <string.h>

/* ---------------------------------------------------------------------------------------- */
/* Classifying the units */

static bool is_cube_mode(GLenum mode)
{
    return mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP;
}

/* GL 1.3, 3.8.9: cube maps need cube completeness always, and mipmap cube completeness when
 * the min filter needs mipmaps (src/core, cs_texture_usable). */
static bool cube_usable(const struct cs_texture *t)
{
    struct cs_tex_image img[6][CS_MAX_LEVELS];
    struct cs_tex_desc d;
    if (!t || t->target != CS_TARGET_CUBE)
        return false;
    emu_tex_desc(t, img, &d);
    return cs_texture_usable(&d);
}

/* One unit's kind.  EXT_texture_cube_map, 3.8.1: "If cube map texturing is enabled at the time
 * a primitive is rasterized and if the set of six targets are not "cube complete", then it is
 * as if texture mapping were disabled."  Such a unit needs the layer only when the host has a
 * lower target enabled there (which Mesa would fall back to); alone, the host already draws it
 * untextured. */
static void classify_unit(const struct cs_unit *un, struct cs_emu_unit_plan *up)
{
    const unsigned cube_bit = CS_BIT(CS_TARGET_CUBE);
    enum cs_tex_target eff = cs_effective_target(un->enabled);
    up->kind = CS_UNIT_HOST;
    if (eff == CS_TEX_CUBE) {
        if (cube_usable(un->bound[CS_TARGET_CUBE])) {
            up->kind = CS_UNIT_CUBE;
            up->cube = un->bound[CS_TARGET_CUBE];
            up->cpu_coords = un->gen_enabled & 0xfu;
        } else if (un->enabled & ~cube_bit) {
            up->kind = CS_UNIT_OFF;
        }
    } else if (eff != CS_TEX_NONE) {
        unsigned mask = 0;
        for (int k = 0; k < 4; k++)
            if ((un->gen_enabled & (1u << k)) && is_cube_mode(un->gen_mode[k]))
                mask |= 1u << k;
        if (mask) {
            up->kind = CS_UNIT_TEXGEN;
            up->cpu_coords = mask;
        }
    }
    memcpy(up->gen_mode, un->gen_mode, sizeof up->gen_mode);
    up->gen_enabled = un->gen_enabled;
}

static unsigned plan_units(const struct cs_context *c)
{
    return c->st.nunits < CS_EMU_UNITS ? c->st.nunits : CS_EMU_UNITS;
}

/* Does any unit have the cube map enabled (then the answer depends on completeness)? */
static bool any_cube_enabled(const struct cs_context *c)
{
    for (unsigned u = 0; u < plan_units(c); u++)
        if (c->st.unit[u].enabled & CS_BIT(CS_TARGET_CUBE))
            return true;
    return false;
}

static void classify(struct cs_context *c, struct cs_emu_plan *p)
{
    bool cube = any_cube_enabled(c);
    if (cube)
        pthread_mutex_lock(&c->share->lock);
    for (unsigned u = 0; u < plan_units(c); u++) {
        classify_unit(&c->st.unit[u], &p->unit[u]);
        unsigned bit = 1u << u;
        switch (p->unit[u].kind) {
        case CS_UNIT_CUBE: p->cube_units |= bit; break;
        case CS_UNIT_OFF: p->off_units |= bit; break;
        case CS_UNIT_TEXGEN: p->texgen_units |= bit; break;
        case CS_UNIT_HOST: break;
        }
    }
    if (cube)
        pthread_mutex_unlock(&c->share->lock);
}

/* ---------------------------------------------------------------------------------------- */
/* GLSL: with a program object current, fixed-function texturing and texgen do not apply. */

static bool program_current(struct cs_context *c, struct cs_emu_plan *p)
{
    if (!cs_emu(c)->glsl)
        return false;
    GLint program = 0;
    c->host->glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    if (!program)
        return false;
    if (p->cube_units)
        cs_emu_glsl_error();
    return true;
}

/* ---------------------------------------------------------------------------------------- */
/* Reading the host's matrices and planes */

static void read_unit(struct cs_context *c, struct cs_emu_plan *p, unsigned u)
{
    const struct cs_host *h = c->host;
    struct cs_emu_unit_plan *up = &p->unit[u];
    struct cs_texgen_unit *tg = &p->priv.texgen[u];
    unsigned needs = 0;
    h->glGetFloatv(GL_TEXTURE_MATRIX, up->tex_matrix);
    tg->enabled = up->cpu_coords;
    for (int k = 0; k < 4; k++) {
        GLenum mode = up->gen_mode[k];
        tg->mode[k] = mode;
        if (!(up->cpu_coords & (1u << k)))
            continue;
        if (mode == GL_OBJECT_LINEAR)
            h->glGetTexGenfv(GL_S + (GLenum)k, GL_OBJECT_PLANE, up->obj_plane[k]);
        if (mode == GL_EYE_LINEAR)
            h->glGetTexGenfv(GL_S + (GLenum)k, GL_EYE_PLANE, up->eye_plane[k]);
        for (int i = 0; i < 4; i++) {
            tg->object_plane[k][i] = up->obj_plane[k][i];
            tg->eye_plane[k][i] = up->eye_plane[k][i];
        }
        if (mode == GL_EYE_LINEAR || mode == GL_SPHERE_MAP || mode == GL_REFLECTION_MAP)
            needs |= 1u;
        if (mode == GL_SPHERE_MAP || mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP)
            needs |= 2u;
    }
    for (int i = 0; i < 16; i++)
        p->priv.tex_matrix[u][i] = up->tex_matrix[i];
    p->priv.needs |= needs << (2 * u);
}

static void read_host(struct cs_context *c, struct cs_emu_plan *p)
{
    const struct cs_host *h = c->host;
    h->glGetFloatv(GL_MODELVIEW_MATRIX, p->modelview);
    h->glGetFloatv(GL_PROJECTION_MATRIX, p->projection);
    h->glGetIntegerv(GL_VIEWPORT, p->viewport);
    p->normalize = h->glIsEnabled(GL_NORMALIZE);
    p->rescale_normal = c->info.major * 10 + c->info.minor >= 12 && h->glIsEnabled(GL_RESCALE_NORMAL);
    for (int i = 0; i < 16; i++)
        p->priv.modelview[i] = p->modelview[i];
    cs_normal_xform_init_d(&p->priv.normal, p->priv.modelview, p->rescale_normal, p->normalize);
    for (int i = 0; i < 9; i++)
        p->normal_matrix[i] = (GLfloat)p->priv.normal.m[i];
    unsigned units = p->cube_units | p->texgen_units, at = c->st.active_unit;
    for (unsigned u = 0; units >> u; u++) {
        if (!(units & (1u << u)))
            continue;
        if (c->info.multitexture && u != at)
            h->glActiveTexture(GL_TEXTURE0 + (at = u));
        read_unit(c, p, u);
    }
    if (at != c->st.active_unit)
        h->glActiveTexture(GL_TEXTURE0 + c->st.active_unit);
}

/* A hash of what the pieces' drawing depends on besides the geometry, for backends' caches. */
static unsigned plan_key(const struct cs_emu_plan *p)
{
    unsigned k = 2166136261u;
    for (unsigned u = 0; u < CS_EMU_UNITS; u++) {
        const struct cs_emu_unit_plan *up = &p->unit[u];
        unsigned word = (unsigned)up->kind | up->cpu_coords << 4;
        for (int c = 0; c < 4; c++)
            word ^= (up->cpu_coords & (1u << c)) ? up->gen_mode[c] << (c * 2) : 0;
        k = (k ^ word) * 16777619u;
    }
    return k;
}

/* ---------------------------------------------------------------------------------------- */

bool cs_emu_plan_build(struct cs_context *c, struct cs_emu_plan *p)
{
    struct cs_emu_context *e = cs_emu(c);
    if (!e)
        return false;
    if (e->plan_valid && e->plan_none && e->plan_serial == c->st.serial &&
        (!e->plan_cube_enabled || e->plan_generation == c->share->generation))
        return false;
    memset(p, 0, sizeof *p);
    classify(c, p);
    e->plan_valid = true;
    e->plan_serial = c->st.serial;
    e->plan_generation = c->share->generation;
    e->plan_cube_enabled = any_cube_enabled(c);
    e->plan_none = !(p->cube_units | p->off_units | p->texgen_units);
    if (e->plan_none)
        return false;
    if (program_current(c, p)) {
        memset(p, 0, sizeof *p);
        return false;                     /* not cached: the program may change */
    }
    read_host(c, p);
    p->key = plan_key(p);
    return true;
}

void cs_emu_texcoord(const struct cs_emu_plan *p, unsigned u, const struct cs_emu_vertex *v,
                     GLfloat out[4])
{
    const struct cs_emu_unit_plan *up = u < CS_EMU_UNITS ? &p->unit[u] : NULL;
    if (!up || (up->kind != CS_UNIT_CUBE && up->kind != CS_UNIT_TEXGEN)) {
        memcpy(out, v->tex[u < CS_EMU_UNITS ? u : 0], 4 * sizeof *out);
        return;
    }
    double cur[4], res[4];
    for (int i = 0; i < 4; i++)
        cur[i] = res[i] = v->tex[u][i];
    if (up->cpu_coords) {
        unsigned needs = p->priv.needs >> (2 * u);
        struct cs_texgen_vertex tv = { .obj = { v->pos[0], v->pos[1], v->pos[2], v->pos[3] } };
        if (needs & 1u)
            cs_mat4_transform_d(p->priv.modelview, tv.obj, tv.eye);
        if (needs & 2u) {
            const double n[3] = { v->normal[0], v->normal[1], v->normal[2] };
            cs_normal_to_eye_d(&p->priv.normal, n, tv.normal);
        }
        cs_texgen_apply_d(&p->priv.texgen[u], &tv, cur, res);
    }
    if (up->kind == CS_UNIT_CUBE)
        cs_mat4_transform_d(p->priv.tex_matrix[u], res, res);
    for (int i = 0; i < 4; i++)
        out[i] = (GLfloat)res[i];
}

void cs_emu_texcoords(const struct cs_emu_plan *p, unsigned u, const struct cs_emu_vertex *v,
                      const unsigned *index, size_t n, GLfloat *out, size_t out_stride,
                      unsigned ncomp)
{
    const struct cs_emu_unit_plan *up = u < CS_EMU_UNITS ? &p->unit[u] : NULL;
    if (!up || (up->kind != CS_UNIT_CUBE && up->kind != CS_UNIT_TEXGEN)) {
        for (size_t k = 0; k < n; k++) {
            size_t i = index ? index[k] : k;
            memcpy(out + i * out_stride, v[i].tex[u < CS_EMU_UNITS ? u : 0], ncomp * sizeof *out);
        }
        return;
    }
    /* read_unit set texgen[u].enabled = cpu_coords: none enabled gives the current values. */
    cs_texgen_batch_f(&p->priv.texgen[u], p->priv.modelview, &p->priv.normal,
                      up->kind == CS_UNIT_CUBE ? p->priv.tex_matrix[u] : NULL, v->pos, v->normal,
                      v->tex[u], sizeof *v, index, n, out, out_stride * sizeof *out, ncomp);
}

/* ---------------------------------------------------------------------------------------- */
/* Host set-up around an emulated draw */

static const GLenum gen_caps[4] = { GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                    GL_TEXTURE_GEN_Q };

static void unit_to(struct cs_context *c, unsigned u)
{
    struct cs_emu_context *e = cs_emu(c);
    if (e->host_unit != u && c->info.multitexture) {
        c->host->glActiveTexture(GL_TEXTURE0 + u);
        e->host_unit = u;
    }
}

static void set_gen(struct cs_context *c, unsigned coords, bool on)
{
    for (int k = 0; k < 4; k++)
        if (coords & (1u << k))
            (on ? c->host->glEnable : c->host->glDisable)(gen_caps[k]);
}

/* The host's lower targets of a unit that the plan wants off (or back on). */
static void set_lower(struct cs_context *c, unsigned enabled, unsigned which, bool on)
{
    for (int t = CS_TARGET_3D; t <= CS_TARGET_1D; t++)
        if (enabled & which & CS_BIT(t))
            (on ? c->host->glEnable : c->host->glDisable)(cs_target_enum((enum cs_target)t));
}

static unsigned plan_mask(const struct cs_emu_plan *p)
{
    return p->cube_units | p->off_units | p->texgen_units;
}

void cs_emu_host_begin(struct cs_context *c, const struct cs_emu_plan *p)
{
    struct cs_emu_context *e = cs_emu(c);
    const struct cs_host *h = c->host;
    const unsigned two_d = CS_BIT(CS_TARGET_2D), others = CS_BIT(CS_TARGET_3D) | CS_BIT(CS_TARGET_1D);
    cs_emu_lists_suspend(c);
    e->host_unit = c->st.active_unit;
    e->bound_mask = 0;
    e->saved_client_unit = GL_TEXTURE0;
    h->glGetIntegerv(GL_MATRIX_MODE, &e->saved_matrix_mode);
    if (c->info.multitexture)
        h->glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &e->saved_client_unit);
    if (p->cube_units && e->saved_matrix_mode != GL_TEXTURE)
        h->glMatrixMode(GL_TEXTURE);
    unsigned units = plan_mask(p);
    for (unsigned u = 0; units >> u; u++) {
        if (!(units & (1u << u)))
            continue;
        const struct cs_unit *un = &c->st.unit[u];
        unit_to(c, u);
        switch (p->unit[u].kind) {
        case CS_UNIT_CUBE:
            set_lower(c, un->enabled, others, false);
            if (!(un->enabled & two_d))
                h->glEnable(GL_TEXTURE_2D);
            set_gen(c, un->gen_enabled, false);
            h->glLoadIdentity();
            break;
        case CS_UNIT_OFF: set_lower(c, un->enabled, others | two_d, false); break;
        case CS_UNIT_TEXGEN: set_gen(c, p->unit[u].cpu_coords, false); break;
        case CS_UNIT_HOST: break;
        }
    }
    e->in_host_draw = true;
}

void cs_emu_host_bind(struct cs_context *c, unsigned unit, GLuint host_texture)
{
    if (unit >= CS_EMU_UNITS)
        return;
    unit_to(c, unit);
    c->host->glBindTexture(GL_TEXTURE_2D, host_texture);
    cs_emu(c)->bound_mask |= 1u << unit;
}

void cs_emu_host_faces(struct cs_context *c, const struct cs_emu_plan *p,
                       const signed char face[CS_EMU_UNITS])
{
    for (unsigned u = 0; p->cube_units >> u; u++) {
        if (!(p->cube_units & (1u << u)) || face[u] < 0 || face[u] > 5)
            continue;
        struct cs_emu_texture *x = cs_emu_texture(c, p->unit[u].cube);
        if (x)
            cs_emu_host_bind(c, u, x->face_host[(int)face[u]]);
    }
}

static void end_unit(struct cs_context *c, const struct cs_emu_plan *p, unsigned u)
{
    const struct cs_host *h = c->host;
    const struct cs_unit *un = &c->st.unit[u];
    const unsigned two_d = CS_BIT(CS_TARGET_2D), others = CS_BIT(CS_TARGET_3D) | CS_BIT(CS_TARGET_1D);
    unit_to(c, u);
    if (cs_emu(c)->bound_mask & (1u << u))
        h->glBindTexture(GL_TEXTURE_2D, emu_host_name(c, un->bound[CS_TARGET_2D]));
    switch (p->unit[u].kind) {
    case CS_UNIT_CUBE:
        if (!(un->enabled & two_d))
            h->glDisable(GL_TEXTURE_2D);
        set_lower(c, un->enabled, others, true);
        set_gen(c, un->gen_enabled, true);
        h->glLoadMatrixf(p->unit[u].tex_matrix);
        break;
    case CS_UNIT_OFF: set_lower(c, un->enabled, others | two_d, true); break;
    case CS_UNIT_TEXGEN: set_gen(c, p->unit[u].cpu_coords, true); break;
    case CS_UNIT_HOST: break;
    }
}

void cs_emu_host_end(struct cs_context *c, const struct cs_emu_plan *p)
{
    struct cs_emu_context *e = cs_emu(c);
    const struct cs_host *h = c->host;
    unsigned units = plan_mask(p) | e->bound_mask;
    for (unsigned u = 0; units >> u; u++)
        if (units & (1u << u))
            end_unit(c, p, u);
    if (p->cube_units && e->saved_matrix_mode != GL_TEXTURE)
        h->glMatrixMode((GLenum)e->saved_matrix_mode);
    unit_to(c, c->st.active_unit);
    if (c->info.multitexture)
        h->glClientActiveTexture((GLenum)e->saved_client_unit);
    e->bound_mask = 0;
    e->in_host_draw = false;
    cs_emu_lists_resume(c);
}
