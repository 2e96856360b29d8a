/* SPDX-License-Identifier: MIT */
/** \file native.c — the host's own cube maps, with the spec's semantics where Mesa deviates.
 *
 * Everything goes straight to the host except what the shadow state must see (track.c).  While
 * no unit has the cube map enabled, every draw slot points at the host: the corrections below
 * cost nothing.  While one does, draws go through wrappers that correct, per unit, two
 * deviations measured on Mesa 22.3 (llvmpipe and softpipe; conformance/expectations.txt):
 *
 * 1. Completeness.  EXT_texture_cube_map, 3.8.1: "If cube map texturing is enabled at the time
 *    a primitive is rasterized and if the set of six targets are not "cube complete", then it is
 *    as if texture mapping were disabled." (3.8.5 says the same of "mipmap cube complete".)
 *    Mesa instead falls back to an enabled 2D/3D/1D texture, and, since it strips texture
 *    borders, calls a cube with one bordered face complete.  The shadow knows completeness
 *    (src/core's rules over what the program specified); the wrapper disables the unit's
 *    targets on the host around the draw.
 * 2. q.  3.8.10: "(The q coordinate can be ignored since it merely scales the vector without
 *    affecting the direction.)"  Mesa divides (s,t,r) by q, so q < 0 flips the direction and
 *    q = 0 destroys it.  Around the draw the host's texture matrix gets (0,0,0,1) as its fourth
 *    row, so the host's q is the incoming q; incoming q ≤ 0 from glTexCoord4 and glMultiTexCoord4
 *    inside Begin/End is replaced by |q| (or 1) when the texture matrix has no translation
 *    column, which leaves the direction M·(s,t,r,q) unchanged.  Not corrected in native: q ≤ 0
 *    from four-component texture coordinate arrays or from TexGen on Q, and q ≤ 0 with a
 *    translating texture matrix (the clip backend computes directions itself and has no such
 *    gaps).
 *
 * Display lists: the host runs a list in one go, so the layer cuts each list it compiles into
 * segments that either draw or change tracked state (track.c, "Segments of a display list"),
 * and corrects each drawing segment for the state the list's earlier segments left; calls
 * compiled into a list are made by the layer when reached.  Not corrected: draws executed
 * while compiling with GL_COMPILE_AND_EXECUTE (the corrections would be compiled too), a list
 * called between a compiled Begin and End (the host runs its first segment only, uncorrected),
 * and a projective texture matrix loaded inside a drawing segment (restored over afterwards).
 */
#include "cs_layer.h"

#include <GL/glext.h>
#include <stdlib.h>
#include <string.h>

struct native {
    struct cs_dispatch base;        /* host + tracking: what the wrappers call */
    bool wrapping;                  /* draw slots point at the wrappers */
    unsigned cached_serial, cached_generation;
    bool cache_valid;
    unsigned cached_incomplete;     /* units with an enabled, incomplete cube map */
    /* What we know of each unit's texture matrix without asking the host (while wrapping:
     * every texture-matrix command in GL_TEXTURE mode forgets the active unit's). */
    GLenum matrix_mode;             /* the host's matrix mode */
    bool texture_mode;              /* ... is GL_TEXTURE */
    unsigned tm_known;              /* units whose flags below are current */
    unsigned tm_translates;         /* the matrix has a translation column */
    unsigned tm_odd_q;              /* its fourth row is not (0,0,0,1) */
    GLfloat tm[CS_MAX_UNITS][16];   /* the matrix, for tm_odd_q units */
    /* The draw in progress (between draw_begin and draw_end, or glBegin and glEnd). */
    struct fix {
        unsigned off_units;         /* units whose targets were switched off */
        unsigned matrix_units;      /* units whose texture matrix was replaced */
        unsigned q_units;           /* units where incoming q <= 0 may be replaced */
        unsigned q_touched;         /* units whose current q was replaced inside Begin/End */
        GLfloat last_tc[CS_MAX_UNITS][4];
    } fix, segment;                 /* glBegin..glEnd; a display list's drawing segment */
    bool wrapping_for_list;         /* wrapping only to see the draws of a list compiled */
    GLboolean list_existed;         /* the list being compiled was defined before glNewList */
};

static struct native *nat(struct cs_context *c) { return c->backend_data; }

static void relearn_matrix_state(struct cs_context *c);

static unsigned cube_enabled_units(const struct cs_state *st)
{
    return st->cube_units;
}

/* Units whose enabled cube map is not complete (cached until the state or a texture changes). */
static unsigned incomplete_units(struct cs_context *c)
{
    struct native *n = nat(c);
    if (n->cache_valid && n->cached_serial == c->st.serial &&
        n->cached_generation == c->share->generation)
        return n->cached_incomplete;
    unsigned mask = 0, cubes = cube_enabled_units(&c->st);
    pthread_mutex_lock(&c->share->lock);
    for (unsigned u = 0; cubes >> u; u++)
        if ((cubes & (1u << u)) && !cs_texture_complete(c->st.unit[u].bound[CS_TARGET_CUBE]))
            mask |= 1u << u;
    n->cached_generation = c->share->generation;
    pthread_mutex_unlock(&c->share->lock);
    n->cached_serial = c->st.serial;
    n->cached_incomplete = mask;
    n->cache_valid = true;
    return mask;
}

static void select_unit(struct cs_context *c, unsigned u)
{
    if (c->info.multitexture)
        c->host->glActiveTexture(GL_TEXTURE0 + u);
}

/* Switch every enabled target of the units in `mask` off on the host, or back on. */
static void set_targets(struct cs_context *c, unsigned mask, bool on)
{
    const struct cs_host *h = c->host;
    for (unsigned u = 0; mask >> u; u++) {
        if (!(mask & (1u << u)))
            continue;
        select_unit(c, u);
        unsigned e = c->st.unit[u].enabled;
        for (int t = 0; t < CS_TARGET_COUNT; t++)
            if (e & CS_BIT(t))
                (on ? h->glEnable : h->glDisable)(cs_target_enum((enum cs_target)t));
    }
}

static bool standard_q_row(const GLfloat m[16])
{
    return m[3] == 0 && m[7] == 0 && m[11] == 0 && m[15] == 1;
}

static bool no_translation(const GLfloat m[16])
{
    return m[12] == 0 && m[13] == 0 && m[14] == 0;
}

/* Learn unit u's texture matrix flags (one host query, then cached until it changes). */
static void learn_matrix(struct cs_context *c, unsigned u)
{
    struct native *n = nat(c);
    unsigned bit = 1u << u;
    select_unit(c, u);
    GLfloat *m = n->tm[u];
    c->host->glGetFloatv(GL_TEXTURE_MATRIX, m);
    n->tm_translates = no_translation(m) ? n->tm_translates & ~bit : n->tm_translates | bit;
    n->tm_odd_q = standard_q_row(m) ? n->tm_odd_q & ~bit : n->tm_odd_q | bit;
    n->tm_known |= bit;
}

/* Load into the host's texture matrix of the units in `mask` either the matrix with a
 * (0,0,0,1) fourth row (replace) or the program's own (restore). */
static void load_matrices(struct cs_context *c, unsigned mask, bool replace)
{
    struct native *n = nat(c);
    const struct cs_host *h = c->host;
    if (!n->texture_mode)
        h->glMatrixMode(GL_TEXTURE);
    for (unsigned u = 0; mask >> u; u++) {
        if (!(mask & (1u << u)))
            continue;
        select_unit(c, u);
        GLfloat m[16];
        memcpy(m, n->tm[u], sizeof m);
        if (replace) {
            m[3] = m[7] = m[11] = 0;
            m[15] = 1;
        }
        h->glLoadMatrixf(m);
    }
    if (!n->texture_mode)
        h->glMatrixMode(n->matrix_mode);
}

/* For each complete cube unit: give the host's texture matrix a (0,0,0,1) fourth row, and note
 * whether incoming q may be replaced without changing the direction. */
static void fix_q(struct cs_context *c, unsigned cubes, struct fix *f)
{
    struct native *n = nat(c);
    for (unsigned u = 0; cubes >> u; u++)
        if ((cubes & (1u << u)) && !(n->tm_known & (1u << u)))
            learn_matrix(c, u);
    f->q_units = cubes & ~n->tm_translates;
    f->matrix_units = cubes & n->tm_odd_q;
    if (f->matrix_units)
        load_matrices(c, f->matrix_units, true);
}

static void unfix_q(struct cs_context *c, struct fix *f)
{
    if (f->matrix_units)
        load_matrices(c, f->matrix_units, false);
}

/* A draw inside glNewList is compiled, not executed: it only starts a drawing segment of the
 * list (track.c).  Between Begin and End (glCallList there) nothing can be corrected. */
static void draw_begin(struct cs_context *c, struct fix *f)
{
    memset(f, 0, offsetof(struct fix, last_tc));
    if (__builtin_expect(c->st.compiling != NULL, 0)) {
        cs_track_segment(c, CS_SEG_DRAW);
        return;
    }
    if (!c->st.cube_units || c->st.in_begin)
        return;
    unsigned off = incomplete_units(c);
    unsigned cubes = cube_enabled_units(&c->st) & ~off;
    if (!off && !cubes)
        return;
    set_targets(c, off, false);
    f->off_units = off;
    fix_q(c, cubes, f);
    select_unit(c, c->st.active_unit);
}

static void draw_end(struct cs_context *c, struct fix *f)
{
    if (!f->off_units && !f->matrix_units && !f->q_touched)
        return;
    set_targets(c, f->off_units, true);
    unfix_q(c, f);
    /* The program's own last coordinates become current again, as it specified them. */
    for (unsigned u = 0; f->q_touched >> u; u++) {
        if (!(f->q_touched & (1u << u)))
            continue;
        const GLfloat *v = f->last_tc[u];
        if (c->info.multitexture)
            c->host->glMultiTexCoord4f(GL_TEXTURE0 + u, v[0], v[1], v[2], v[3]);
        else
            c->host->glTexCoord4f(v[0], v[1], v[2], v[3]);
    }
    select_unit(c, c->st.active_unit);
    memset(f, 0, offsetof(struct fix, last_tc));
}

#define WRAP(name)                                                                      \
    static void GLAPIENTRY fix_##name CS_PARAMS_##name                                  \
    {                                                                                   \
        struct cs_context *c = cs_ctx();                                                \
        struct fix f;                                                                   \
        draw_begin(c, &f);                                                              \
        nat(c)->base.name CS_ARGS_##name;                                               \
        draw_end(c, &f);                                                                \
    }

#define DRAW_SLOTS(X)                                                                   \
    X(glDrawArrays) X(glDrawElements) X(glDrawRangeElements) X(glMultiDrawArrays)       \
    X(glMultiDrawElements) X(glDrawArraysInstanced) X(glDrawElementsInstanced)          \
    X(glDrawElementsBaseVertex) X(glDrawRangeElementsBaseVertex)                        \
    X(glDrawElementsInstancedBaseVertex) X(glMultiDrawElementsBaseVertex)               \
    X(glDrawArraysIndirect) X(glDrawElementsIndirect) X(glDrawPixels) X(glBitmap)       \
    X(glCopyPixels) X(glEvalMesh1) X(glEvalMesh2) X(glRectd) X(glRectf) X(glRecti)      \
    X(glRects) X(glRectdv) X(glRectfv) X(glRectiv) X(glRectsv)

DRAW_SLOTS(WRAP)

/* A display list runs segment by segment (track.c): each drawing segment is corrected for the
 * state the list's earlier segments left.  A list may change matrices and the matrix mode
 * anywhere: relearn before each drawing segment and after the list. */
static void around_segment(struct cs_context *c, bool before)
{
    struct native *n = nat(c);
    if (c->st.in_begin)
        return;                 /* a list called between Begin and End: vertices only */
    if (before) {
        relearn_matrix_state(c);
        draw_begin(c, &n->segment);
    } else {
        draw_end(c, &n->segment);
    }
}

static void GLAPIENTRY fix_glCallList(GLuint list)
{
    struct cs_context *c = cs_ctx();
    cs_track_call_list_around(c, list, around_segment);
    if (!c->st.in_begin)
        relearn_matrix_state(c);
}

static void GLAPIENTRY fix_glCallLists(GLsizei n, GLenum type, const void *lists)
{
    struct cs_context *c = cs_ctx();
    cs_track_call_lists_around(c, n, type, lists, around_segment);
    if (!c->st.in_begin)
        relearn_matrix_state(c);
}

static void GLAPIENTRY fix_glBegin(GLenum mode)
{
    struct cs_context *c = cs_ctx();
    struct fix *f = &nat(c)->fix;
    draw_begin(c, f);
    nat(c)->base.glBegin(mode);            /* sets c->st.in_begin (track.c) */
}

static void GLAPIENTRY fix_glEnd(void)
{
    struct cs_context *c = cs_ctx();
    struct fix *f = &nat(c)->fix;
    nat(c)->base.glEnd();
    draw_end(c, f);
}

/* ---------------------------------------------------------------------------------------- */
/* Incoming q inside Begin/End */

/* Send (s,t,r,q) for unit u, replacing q <= 0 where that keeps the direction. */
static void texcoord4(struct cs_context *c, unsigned u, GLfloat s, GLfloat t, GLfloat r, GLfloat q,
                      bool multi)
{
    struct fix *f = &nat(c)->fix;
    if (c->st.in_begin && u < CS_MAX_UNITS && (f->q_units & (1u << u)) && !(q > 0)) {
        f->last_tc[u][0] = s, f->last_tc[u][1] = t, f->last_tc[u][2] = r, f->last_tc[u][3] = q;
        f->q_touched |= 1u << u;
        q = q < 0 ? -q : 1.0f;
    }
    if (multi)
        c->host->glMultiTexCoord4f(GL_TEXTURE0 + u, s, t, r, q);
    else
        c->host->glTexCoord4f(s, t, r, q);
}

#define TC4(suffix, type)                                                                \
    static void GLAPIENTRY fix_glTexCoord4##suffix(type s, type t, type r, type q)       \
    {                                                                                    \
        texcoord4(cs_ctx(), 0, (GLfloat)s, (GLfloat)t, (GLfloat)r, (GLfloat)q, false);   \
    }                                                                                    \
    static void GLAPIENTRY fix_glTexCoord4##suffix##v(const type *v)                     \
    {                                                                                    \
        texcoord4(cs_ctx(), 0, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3], false); \
    }                                                                                    \
    static void GLAPIENTRY fix_glMultiTexCoord4##suffix(GLenum unit, type s, type t, type r, type q) \
    {                                                                                    \
        texcoord4(cs_ctx(), unit - GL_TEXTURE0, (GLfloat)s, (GLfloat)t, (GLfloat)r, (GLfloat)q, true); \
    }                                                                                    \
    static void GLAPIENTRY fix_glMultiTexCoord4##suffix##v(GLenum unit, const type *v)   \
    {                                                                                    \
        texcoord4(cs_ctx(), unit - GL_TEXTURE0, (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], \
                  (GLfloat)v[3], true);                                                  \
    }
TC4(s, GLshort)
TC4(i, GLint)
TC4(f, GLfloat)
TC4(d, GLdouble)

#define TC4_SLOTS(X)                                                                     \
    X(glTexCoord4s) X(glTexCoord4sv) X(glTexCoord4i) X(glTexCoord4iv) X(glTexCoord4f)     \
    X(glTexCoord4fv) X(glTexCoord4d) X(glTexCoord4dv) X(glMultiTexCoord4s)                \
    X(glMultiTexCoord4sv) X(glMultiTexCoord4i) X(glMultiTexCoord4iv) X(glMultiTexCoord4f) \
    X(glMultiTexCoord4fv) X(glMultiTexCoord4d) X(glMultiTexCoord4dv)

/* ---------------------------------------------------------------------------------------- */
/* Texture-matrix changes, followed only while wrapping */

#define MATRIX_SLOTS(X)                                                                  \
    X(glLoadIdentity) X(glLoadMatrixf) X(glLoadMatrixd) X(glMultMatrixf) X(glMultMatrixd) \
    X(glLoadTransposeMatrixf) X(glLoadTransposeMatrixd) X(glMultTransposeMatrixf)         \
    X(glMultTransposeMatrixd) X(glRotatef) X(glRotated) X(glTranslatef) X(glTranslated)   \
    X(glScalef) X(glScaled) X(glFrustum) X(glOrtho) X(glPushMatrix) X(glPopMatrix)

/* In GL_TEXTURE mode every matrix command changes the active unit's texture matrix. */
#define FORGET(name)                                                                    \
    static void GLAPIENTRY tm_##name CS_PARAMS_##name                                   \
    {                                                                                   \
        struct cs_context *c = cs_ctx();                                                \
        if (c->st.active_unit < CS_MAX_UNITS)                                           \
            nat(c)->tm_known &= ~(1u << c->st.active_unit);                             \
        nat(c)->base.name CS_ARGS_##name;                                               \
    }
MATRIX_SLOTS(FORGET)

static void set_matrix_slots(struct cs_context *c)
{
    struct native *n = nat(c);
    bool on = n->wrapping && n->texture_mode;
#define SLOT(name) c->dispatch.name = on ? tm_##name : n->base.name;
    MATRIX_SLOTS(SLOT)
#undef SLOT
}

static void set_matrix_mode(struct cs_context *c, GLenum mode)
{
    struct native *n = nat(c);
    n->matrix_mode = mode;
    n->texture_mode = mode == GL_TEXTURE;
    set_matrix_slots(c);
}

/* The host's matrix mode after something we do not follow command by command (a display
 * list, PopAttrib of TRANSFORM_BIT); every texture matrix may have changed too. */
static void learn_matrix_state(struct cs_context *c)
{
    GLint mode = GL_MODELVIEW;
    c->host->glGetIntegerv(GL_MATRIX_MODE, &mode);
    nat(c)->tm_known = 0;
    set_matrix_mode(c, (GLenum)mode);
}

static void relearn_matrix_state(struct cs_context *c)
{
    if (!(c->st.compiling && c->st.compile_mode == GL_COMPILE))
        learn_matrix_state(c);
}

static void GLAPIENTRY tm_glMatrixMode(GLenum mode)
{
    struct cs_context *c = cs_ctx();
    nat(c)->base.glMatrixMode(mode);
    if (c->st.compiling && c->st.compile_mode == GL_COMPILE)
        return;                             /* compiled, not executed */
    if (mode == GL_MODELVIEW || mode == GL_PROJECTION || mode == GL_TEXTURE || mode == GL_COLOR)
        set_matrix_mode(c, mode);
}

/* Mesa 22.3 (llvmpipe and softpipe): after glPopAttrib has restored the current values
 * (CURRENT_BIT), the next draw can still use one set before the pop — a glTexCoord after a
 * texture upload inside the pushed frame (tests/difftest rule D9, seed 4553) — though glGet reports
 * the restored one.  GL 1.3 6.1.14: PopAttrib restores "the values of the state variables";
 * setting the reported values again makes the host draw with them.  Not while compiling (the
 * calls would go into the list) nor inside Begin/End (PopAttrib is an error there). */
static void reissue_current(struct cs_context *c)
{
    if (c->st.compiling || c->st.in_begin)
        return;
    cs_host_reissue_current(c);
}

static void GLAPIENTRY tm_glPopAttrib(void)
{
    struct cs_context *c = cs_ctx();
    int d = c->st.attrib_depth;
    bool current = d > 0 && c->st.attrib && (c->st.attrib[d - 1].mask & GL_CURRENT_BIT);
    nat(c)->base.glPopAttrib();
    relearn_matrix_state(c);
    if (current)
        reissue_current(c);
}

/* A list compiled must have its draws seen (they start its drawing segments, track.c), even if
 * no cube map is enabled yet: wrap while compiling. */
static void set_wrapping(struct cs_context *c, bool on);

/* "The display list is not defined until EndList": until then IsList answers for the list
 * as it was before NewList, whatever of it the host has already received (track.c). */
static GLboolean GLAPIENTRY list_glIsList(GLuint list)
{
    struct cs_context *c = cs_ctx();
    struct native *n = nat(c);
    GLboolean host = n->base.glIsList(list);
    if (c->st.compiling && c->st.compiling->name == list && !c->st.in_begin)
        return n->list_existed;
    return host;
}

static void GLAPIENTRY list_glNewList(GLuint list, GLenum mode)
{
    struct cs_context *c = cs_ctx();
    struct native *n = nat(c);
    if (!c->st.compiling && !c->st.in_begin && list)
        n->list_existed = c->host->glIsList(list);
    n->base.glNewList(list, mode);
    if (c->st.compiling && !n->wrapping) {
        set_wrapping(c, true);
        n->wrapping_for_list = true;
    }
}

static void GLAPIENTRY list_glEndList(void)
{
    struct cs_context *c = cs_ctx();
    struct native *n = nat(c);
    n->base.glEndList();
    if (!c->st.compiling && n->wrapping_for_list && !cube_enabled_units(&c->st))
        set_wrapping(c, false);
}

/* While compiling, the host's list may be one of the continuations the program's list is cut
 * into (track.c): LIST_INDEX is "the name of the display list currently under construction". */
#define LIST_INDEX_QUERY(suffix, type, value)                                              \
    static void GLAPIENTRY list_glGet##suffix(GLenum pname, type *v)                       \
    {                                                                                      \
        struct cs_context *c = cs_ctx();                                                   \
        nat(c)->base.glGet##suffix(pname, v);                                              \
        if (pname == GL_LIST_INDEX && c->st.compiling && v && !c->st.in_begin)             \
            *v = (type)(value);                                                            \
    }
LIST_INDEX_QUERY(Integerv, GLint, c->st.compiling->name)
LIST_INDEX_QUERY(Floatv, GLfloat, c->st.compiling->name)
LIST_INDEX_QUERY(Doublev, GLdouble, c->st.compiling->name)
LIST_INDEX_QUERY(Booleanv, GLboolean, c->st.compiling->name != 0)

/* Point the draw and q slots at the wrappers, or back at the host. */
static void set_wrapping(struct cs_context *c, bool on)
{
    struct native *n = nat(c);
    struct cs_dispatch *d = &c->dispatch;
    const struct cs_dispatch *b = &n->base;
    const struct cs_host *h = c->host;
#define SLOT(name) d->name = on && b->name ? fix_##name : b->name;
    SLOT(glBegin)
    SLOT(glEnd)
    SLOT(glCallList)
    SLOT(glCallLists)
    DRAW_SLOTS(SLOT)
#undef SLOT
    d->glMatrixMode = on ? tm_glMatrixMode : b->glMatrixMode;
    d->glPopAttrib = on ? tm_glPopAttrib : b->glPopAttrib;
    /* The q wrappers call glMultiTexCoord4f / glTexCoord4f on the host. */
    bool q_ok = on && h->glTexCoord4f && (!c->info.multitexture || h->glMultiTexCoord4f);
#define SLOT(name) d->name = q_ok ? fix_##name : b->name;
    TC4_SLOTS(SLOT)
#undef SLOT
    n->wrapping = on;
    n->wrapping_for_list = false;
    if (on) {
        learn_matrix_state(c);              /* nothing was followed while not wrapping */
        reissue_current(c);                 /* a pop before it may have left a stale value */
    }
    else
        set_matrix_slots(c);
}

/* The wrappers go in when a cube map is first enabled and stay: a program that uses cube maps
 * tends to toggle them per object, and rewriting the slots each time costs more than the
 * wrappers' per-draw check (a few comparisons when nothing needs correcting).  A program that
 * never enables a cube map never has them. */
static void native_enables_changed(struct cs_context *c)
{
    struct native *n = nat(c);
    if (n && cube_enabled_units(&c->st)) {
        if (!n->wrapping)
            set_wrapping(c, true);
        n->wrapping_for_list = false;
    }
}

static bool native_usable(const struct cs_host_info *info, const char **why)
{
    if (info->gles || info->core_profile || info->ff_cube)
        return true;
    *why = "the host has no fixed-function cube maps";
    return false;
}

static void native_attach(struct cs_context *c)
{
    if (c->info.gles)
        return;                               /* OpenGL ES: pure pass-through */
    struct native *n = c->backend_data;
    if (!n) {
        n = calloc(1, sizeof *n);
        if (!n) {
            cs_error_once("oom-native", "out of memory; native passes through uncorrected");
            return;
        }
        c->backend_data = n;
    }
    cs_track_install(c, &c->dispatch);
    n->base = c->dispatch;
    n->wrapping = false;
    if (n->base.glNewList && n->base.glEndList) {
        c->dispatch.glNewList = list_glNewList;
        c->dispatch.glEndList = list_glEndList;
    }
#define SLOT(name) if (n->base.name) c->dispatch.name = list_##name;
    SLOT(glGetIntegerv) SLOT(glGetFloatv) SLOT(glGetDoublev) SLOT(glGetBooleanv) SLOT(glIsList)
#undef SLOT
    native_enables_changed(c);
}

static void native_detach(struct cs_context *c)
{
    free(c->backend_data);
    c->backend_data = NULL;
}

const struct cs_backend cs_backend_native = {
    .name = "native",
    .emulates = false,
    .usable = native_usable,
    .attach = native_attach,
    .detach = native_detach,
    .enables_changed = native_enables_changed,
};
