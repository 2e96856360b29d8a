/* SPDX-License-Identifier: MIT */
/** \file emu_api_param.c — cube-map parameters, TexStorage2D, GenerateMipmap and FBO faces under emulation.
 *
 * "Texture parameters for a cube map texture apply to cube map as a whole" (EXT 3.8.3): each
 * is set on the six faces' host 2D textures and read back from face 0.  Storage and mipmap
 * generation run on every face; a face attached to a framebuffer is its host 2D texture, and
 * the attachment queries give the program's names back.  Commands of 1D and 3D textures are
 * guarded so that no cube enumerant reaches the host through them.
 */
#include "emu_internal.h"

#include <stdlib.h>
#include <string.h>

static struct cs_emu_context *emu(struct cs_context *c) { return cs_emu(c); }

static int floor_log2(GLsizei v)
{
    int k = 0;
    while (v >>= 1)
        k++;
    return k;
}

/* ---------------------------------------------------------------------------------------- */
/* Parameters: "Texture parameters for a cube map texture apply to cube map as a whole; the
 * six distinct 2D texture images use the texture parameters of the cube map itself."
 * (EXT_texture_cube_map, 3.8.3) */

enum param_kind { P_I, P_F, P_IV, P_FV, P_IIV, P_IUIV };

struct param_call {
    enum param_kind kind;
    GLenum pname;
    GLint i;
    GLfloat f;
    const void *v;
    bool ok;
    struct cs_emu_texture *x;         /* the cube: its attribute-stack copy follows the change */
};

static void note_param(struct cs_context *c, struct cs_emu_texture *x, GLenum pname);

static bool face_param(struct cs_context *c, int face, void *arg)
{
    struct param_call *a = arg;
    const struct cs_host *h = c->host;
    const GLenum t2 = GL_TEXTURE_2D;
    cs_stash_host_error(c);
    switch (a->kind) {
    case P_I: h->glTexParameteri(t2, a->pname, a->i); break;
    case P_F: h->glTexParameterf(t2, a->pname, a->f); break;
    case P_IV: h->glTexParameteriv(t2, a->pname, a->v); break;
    case P_FV: h->glTexParameterfv(t2, a->pname, a->v); break;
    case P_IIV: h->glTexParameterIiv(t2, a->pname, a->v); break;
    case P_IUIV: h->glTexParameterIuiv(t2, a->pname, a->v); break;
    }
    a->ok = cs_host_error_after(c) == 0;
    if (a->ok && face == 0)
        note_param(c, a->x, a->pname);
    if (a->ok && face == 0) {
        /* What completeness depends on, as the host understood the value. */
        GLint v = 0;
        if (a->pname == GL_TEXTURE_MIN_FILTER || a->pname == GL_TEXTURE_BASE_LEVEL ||
            a->pname == GL_TEXTURE_MAX_LEVEL || a->pname == GL_GENERATE_MIPMAP) {
            h->glGetTexParameteriv(t2, a->pname, &v);
            a->i = v;
        }
    }
    return a->ok;
}

static void cube_param(struct cs_context *c, struct param_call *a)
{
    struct cs_emu_texture *x;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_bound_cube(c, &x);
    if (!t) {
        emu_oom(c, "glTexParameter");
    } else {
        a->x = x;
        emu_with_faces(c, x, 0x3f, face_param, a);
        if (a->ok) {
            cs_texture_set_param(t, a->pname, a->i);
            emu_cube_changed(c, t);
        }
    }
    pthread_mutex_unlock(&c->share->lock);
}

/* TEXTURE_CUBE_MAP is ours; faces and proxies are INVALID_ENUM (GL 1.3, 3.8.11: "GetTexParameteriv
 * or GetTexParameterfv may not be called with a proxy texture target"); the rest is the host's. */
static int param_target(struct cs_context *c, GLenum target, const char *caller)
{
    int face;
    enum emu_cube_enum k = emu_cube_enum_of(target, &face);
    if (k == EMU_CUBE_MAP)
        return 1;
    if (k != EMU_NOT_CUBE) {
        emu_error(c, GL_INVALID_ENUM, caller);
        return -1;
    }
    return 0;
}

#define TEX_PARAM(sfx, ptype, pk, ...)                                                     \
    static void GLAPIENTRY emu_glTexParameter##sfx(GLenum target, GLenum pname, ptype param)  \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        int k = param_target(c, target, "glTexParameter" #sfx "(target)");                   \
        if (k > 0 && (pk == P_I || pk == P_F || param))                                  \
            cube_param(c, &(struct param_call){ .kind = pk, .pname = pname, __VA_ARGS__ }); \
        else if (k == 0)                                                                     \
            c->host->glTexParameter##sfx(target, pname, param);                              \
    }
TEX_PARAM(i, GLint, P_I, .i = param)
TEX_PARAM(f, GLfloat, P_F, .f = param, .i = (GLint)param)
TEX_PARAM(iv, const GLint *, P_IV, .v = param, .i = param ? param[0] : 0)
TEX_PARAM(fv, const GLfloat *, P_FV, .v = param, .i = param ? (GLint)param[0] : 0)
TEX_PARAM(Iiv, const GLint *, P_IIV, .v = param, .i = param ? param[0] : 0)
TEX_PARAM(Iuiv, const GLuint *, P_IUIV, .v = param, .i = param ? (GLint)param[0] : 0)

enum get_kind { G_IV, G_FV, G_IIV, G_IUIV };
struct get_call { enum get_kind kind; GLenum pname; void *v; };

static bool face_get_param(struct cs_context *c, int face, void *arg)
{
    struct get_call *a = arg;
    const struct cs_host *h = c->host;
    switch (a->kind) {
    case G_IV: h->glGetTexParameteriv(GL_TEXTURE_2D, a->pname, a->v); break;
    case G_FV: h->glGetTexParameterfv(GL_TEXTURE_2D, a->pname, a->v); break;
    case G_IIV: h->glGetTexParameterIiv(GL_TEXTURE_2D, a->pname, a->v); break;
    case G_IUIV: h->glGetTexParameterIuiv(GL_TEXTURE_2D, a->pname, a->v); break;
    }
    return false;
}

static void cube_get_param(struct cs_context *c, struct get_call *a)
{
    struct cs_emu_texture *x;
    pthread_mutex_lock(&c->share->lock);
    if (!emu_bound_cube(c, &x))
        emu_oom(c, "glGetTexParameter");
    else
        emu_with_faces(c, x, 1u, face_get_param, a);
    pthread_mutex_unlock(&c->share->lock);
}

#define GET_TEX_PARAM(sfx, ptype, gk)                                                      \
    static void GLAPIENTRY emu_glGetTexParameter##sfx(GLenum target, GLenum pname,           \
                                                      ptype *params)                         \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        int k = param_target(c, target, "glGetTexParameter" #sfx "(target)");                \
        if (k > 0)                                                                           \
            cube_get_param(c, &(struct get_call){ gk, pname, params });                    \
        else if (k == 0)                                                                     \
            c->host->glGetTexParameter##sfx(target, pname, params);                          \
    }
GET_TEX_PARAM(iv, GLint, G_IV)
GET_TEX_PARAM(fv, GLfloat, G_FV)
GET_TEX_PARAM(Iiv, GLint, G_IIV)
GET_TEX_PARAM(Iuiv, GLuint, G_IUIV)

/* ---------------------------------------------------------------------------------------- */
/* The attribute stack's part of cube objects.  GL 1.3, 6.1.14: "When PushAttrib is called with
 * TEXTURE_BIT set, the priorities, border colors, filter modes, and wrap modes of the currently
 * bound texture objects, as well as the current texture bindings and enables, are pushed onto
 * the attribute stack. (Unbound texture objects are not pushed or restored.) When an attribute
 * set that includes texture information is popped, the bindings and enables are first restored
 * to their pushed values, then the bound texture objects' priorities, border colors, filter
 * modes, and wrap modes are restored to their pushed values."  A cube object's parameters live
 * in its faces' host textures, which the host's own stack never sees bound: the layer saves
 * them, every parameter the host (Mesa) saves with the object (the 1.2 LOD and level ones
 * too), read from face 0 and put back on all six (regress/clip-popattrib-cube-params, 5289). */

static const GLenum attrib_pnames[] = {
    GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T,
    GL_TEXTURE_WRAP_R, GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_PRIORITY, GL_TEXTURE_MIN_LOD,
    GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_LOD_BIAS,
    GL_GENERATE_MIPMAP, GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC, GL_DEPTH_TEXTURE_MODE,
};
#define NPARAMS CS_EMU_ATTRIB_PARAMS
_Static_assert(sizeof attrib_pnames / sizeof attrib_pnames[0] == NPARAMS, "attrib_pnames");

/* Their initial values (GL 1.3, table 6.16; 1.4: GENERATE_MIPMAP, the depth texture ones). */
static const GLfloat attrib_initial[NPARAMS][4] = {
    { GL_NEAREST_MIPMAP_LINEAR }, { GL_LINEAR }, { GL_REPEAT }, { GL_REPEAT }, { GL_REPEAT },
    { 0, 0, 0, 0 }, { 1 }, { -1000 }, { 1000 }, { 0 }, { 1000 }, { 0 }, { GL_FALSE },
    { GL_NONE }, { GL_LEQUAL }, { GL_LUMINANCE },
};

struct saved_cube {
    struct cs_texture *t;             /* kept alive by the shadow frame's binding */
    GLfloat v[NPARAMS][4];
    unsigned ok;                      /* bit k: attrib_pnames[k] read */
    bool fresh;                       /* no face textures at the push: the initial state */
};
struct emu_param_frame {
    struct cs_texture **hi;           /* cube bindings of units CS_MAX_UNITS.. (refs held) */
    unsigned nhi;
    size_t n;
    struct saved_cube cube[];
};

static void frame_free(struct emu_param_frame *f)
{
    if (!f)
        return;
    for (unsigned i = 0; i < f->nhi; i++)
        cs_texture_unref(f->hi[i]);
    free(f->hi);
    free(f);
}

/* The units beyond the shadow's whose cube bindings the layer keeps (cube_hi). */
static unsigned hi_units(const struct cs_emu_context *e)
{
    return e->cube_hi && e->max_units > CS_MAX_UNITS ? e->max_units - CS_MAX_UNITS : 0;
}

/* Units beyond the shadow's keep their cube bindings in the layer (cube_hi); Mesa's stack
 * saves every unit's bindings, so the frame saves those (seed 56539: a cube bound through unit
 * 40 after the push stayed bound after the pop, and a TexSubImage2D of the default cube's
 * empty face succeeded). */
static bool push_hi_bindings(struct cs_emu_context *e, struct emu_param_frame *f)
{
    unsigned nhi = hi_units(e);
    if (!nhi)
        return true;
    if (!(f->hi = calloc(nhi, sizeof *f->hi)))
        return false;
    f->nhi = nhi;
    for (unsigned i = 0; i < nhi; i++)
        cs_texture_ref(f->hi[i] = e->cube_hi[i]);
    return true;
}

static void pop_hi_bindings(struct cs_context *c, struct emu_param_frame *f)
{
    struct cs_emu_context *e = emu(c);
    for (unsigned i = 0; e->cube_hi && i < f->nhi; i++) {
        struct cs_texture *t = f->hi[i];  /* rebind_deleted_cubes replaced the deleted ones */
        cs_texture_unref(e->cube_hi[i]);
        e->cube_hi[i] = t;                /* the frame's reference passes to the binding */
        f->hi[i] = NULL;
    }
    c->st.serial++;
}

/* Enum and integer values go back as integers (exact), the others as floats. */
static bool float_param(GLenum pname)
{
    return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_PRIORITY ||
           pname == GL_TEXTURE_MIN_LOD || pname == GL_TEXTURE_MAX_LOD ||
           pname == GL_TEXTURE_LOD_BIAS;
}

/* Parameter k of the host texture bound now on `target`, as the host holds it (false: it has
 * none). */
static bool read_target_param(struct cs_context *c, GLenum target, size_t k, GLfloat v[4])
{
    if (float_param(attrib_pnames[k])) {
        c->host->glGetTexParameterfv(target, attrib_pnames[k], v);
    } else {
        GLint i = 0;
        c->host->glGetTexParameteriv(target, attrib_pnames[k], &i);
        v[0] = (GLfloat)i;
    }
    return c->host->glGetError() == GL_NO_ERROR;
}

static bool read_param(struct cs_context *c, size_t k, GLfloat v[4])
{
    return read_target_param(c, GL_TEXTURE_2D, k, v);
}

void emu_copy_tex_params(struct cs_context *c, GLenum target, GLuint from, GLuint to)
{
    GLfloat v[NPARAMS][4];
    unsigned ok = 0;
    cs_stash_host_error(c);
    c->host->glBindTexture(target, from);
    for (size_t k = 0; k < NPARAMS; k++)
        if (read_target_param(c, target, k, v[k]))
            ok |= 1u << k;
    c->host->glBindTexture(target, to);
    for (size_t k = 0; k < NPARAMS; k++) {
        if (!(ok & (1u << k)))
            continue;
        if (float_param(attrib_pnames[k]))
            c->host->glTexParameterfv(target, attrib_pnames[k], v[k]);
        else
            c->host->glTexParameteri(target, attrib_pnames[k], (GLint)v[k][0]);
    }
    while (c->host->glGetError() != GL_NO_ERROR)
        ;
}

/* The cube's copy, read whole from face 0 (a copy the layer does not have). */
static bool face_read_all(struct cs_context *c, int face, void *arg)
{
    struct cs_emu_texture *x = arg;
    (void)face;
    cs_stash_host_error(c);
    x->attrib_ok = 0;
    for (size_t k = 0; k < NPARAMS; k++)
        if (read_param(c, k, x->attrib[k]))
            x->attrib_ok |= 1u << k;
    x->attrib_known = true;
    return false;
}

/* A parameter was just set on the faces, face 0 bound: the copy takes the host's value. */
static void note_param(struct cs_context *c, struct cs_emu_texture *x, GLenum pname)
{
    for (size_t k = 0; x && x->attrib_known && k < NPARAMS; k++) {
        if (attrib_pnames[k] != pname)
            continue;
        cs_stash_host_error(c);
        if (read_param(c, k, x->attrib[k]))
            x->attrib_ok |= 1u << k;
        return;
    }
}

void emu_cube_params_fresh(struct cs_emu_texture *x)
{
    memcpy(x->attrib, attrib_initial, sizeof x->attrib);
    x->attrib_ok = (1u << NPARAMS) - 1;
    x->attrib_known = true;
}

static bool face_restore(struct cs_context *c, int face, void *arg)
{
    const struct saved_cube *s = arg;
    (void)face;
    cs_stash_host_error(c);
    for (size_t k = 0; k < NPARAMS; k++) {
        if (!(s->ok & (1u << k)))
            continue;
        if (float_param(attrib_pnames[k]))
            c->host->glTexParameterfv(GL_TEXTURE_2D, attrib_pnames[k], s->v[k]);
        else
            c->host->glTexParameteri(GL_TEXTURE_2D, attrib_pnames[k], (GLint)s->v[k][0]);
    }
    while (c->host->glGetError() != GL_NO_ERROR)
        ;
    return true;
}

void emu_cube_params_push(struct cs_context *c, GLbitfield mask)
{
    int d = c->st.attrib_depth - 1;
    if (d < 0 || d >= CS_MAX_ATTRIB_DEPTH)
        return;
    struct cs_emu_context *e = emu(c);
    frame_free(e->param_frame[d]);
    e->param_frame[d] = NULL;
    if (!(mask & GL_TEXTURE_BIT))
        return;
    unsigned nunits = c->st.nunits < CS_MAX_UNITS ? c->st.nunits : CS_MAX_UNITS;
    struct emu_param_frame *f = calloc(1, sizeof *f + (nunits + hi_units(e)) * sizeof f->cube[0]);
    if (!f || !push_hi_bindings(e, f)) {
        frame_free(f);
        emu_oom(c, "glPushAttrib");
        return;
    }
    /* Mesa's own glPushAttrib changes no state: consecutive glBegin/glEnd blocks around it are
     * still drawn as one, and a layer binding the faces to read them would end that (its quads
     * are split by another rule then: seed 1971).  The parameters come from the layer's copy. */
    pthread_mutex_lock(&c->share->lock);
    for (unsigned u = 0; u < nunits + f->nhi; u++) {
        struct cs_texture *t = u < nunits ? c->st.unit[u].bound[CS_TARGET_CUBE] : f->hi[u - nunits];
        bool seen = !t;
        for (size_t i = 0; i < f->n && !seen; i++)
            seen = f->cube[i].t == t;
        if (seen)
            continue;
        struct emu_tex *et = emu_tex_of(t);
        struct saved_cube *s = &f->cube[f->n++];
        s->t = t;
        s->fresh = !et || !et->host_target;
        if (s->fresh) {                   /* no face textures yet: the initial state */
            memcpy(s->v, attrib_initial, sizeof s->v);
            s->ok = (1u << NPARAMS) - 1;
            continue;
        }
        if (!et->pub.attrib_known)
            emu_with_faces(c, &et->pub, 1u, face_read_all, &et->pub);
        memcpy(s->v, et->pub.attrib, sizeof s->v);
        s->ok = et->pub.attrib_ok;
    }
    pthread_mutex_unlock(&c->share->lock);
    e->param_frame[d] = f;
}

void emu_cube_params_pop(struct cs_context *c)
{
    int d = c->st.attrib_depth - 1;
    if (d < 0 || d >= CS_MAX_ATTRIB_DEPTH || !emu(c)->param_frame[d])
        return;
    struct emu_param_frame *f = emu(c)->param_frame[d];
    emu(c)->param_frame[d] = NULL;
    pop_hi_bindings(c, f);
    pthread_mutex_lock(&c->share->lock);
    for (size_t i = 0; i < f->n; i++) {
        struct saved_cube *s = &f->cube[i];
        const struct emu_tex *et = emu_tex_of(s->t);
        if (s->fresh && (!et || !et->host_target))
            continue;                     /* still without face textures: still initial */
        struct cs_emu_texture *x = cs_emu_texture(c, s->t);
        if (!x)
            continue;
        emu_with_faces(c, x, 0x3f, face_restore, s);
        memcpy(x->attrib, s->v, sizeof x->attrib);
        x->attrib_ok = s->ok;
        x->attrib_known = true;
        for (size_t k = 0; k < NPARAMS; k++)
            if (s->ok & (1u << k))
                cs_texture_set_param(s->t, attrib_pnames[k], (GLint)s->v[k][0]);
        emu_cube_changed(c, s->t);
    }
    pthread_mutex_unlock(&c->share->lock);
    frame_free(f);
}

struct cs_texture **emu_cube_params_hi(struct cs_context *c, unsigned *n)
{
    int d = c->st.attrib_depth - 1;
    struct emu_param_frame *f = d >= 0 && d < CS_MAX_ATTRIB_DEPTH ? emu(c)->param_frame[d] : NULL;
    *n = f ? f->nhi : 0;
    return f ? f->hi : NULL;
}

void emu_cube_params_retarget(struct cs_context *c, const struct cs_texture *from,
                              struct cs_texture *to)
{
    int d = c->st.attrib_depth - 1;
    struct emu_param_frame *f = d >= 0 && d < CS_MAX_ATTRIB_DEPTH ? emu(c)->param_frame[d] : NULL;
    for (size_t i = 0; f && i < f->n; i++)
        if (f->cube[i].t == from)
            f->cube[i].t = to;
}

void emu_cube_params_free(struct cs_context *c)
{
    for (int d = 0; d < CS_MAX_ATTRIB_DEPTH; d++) {
        frame_free(emu(c)->param_frame[d]);
        emu(c)->param_frame[d] = NULL;
    }
}

/* ---------------------------------------------------------------------------------------- */
/* TexStorage2D and GenerateMipmap on the whole cube map */

struct storage_call { GLsizei levels; GLenum ifmt; GLsizei w, h; bool ok; };

static bool face_storage(struct cs_context *c, int face, void *arg)
{
    struct storage_call *a = arg;
    cs_stash_host_error(c);
    c->host->glTexStorage2D(GL_TEXTURE_2D, a->levels, a->ifmt, a->w, a->h);
    a->ok = cs_host_error_after(c) == 0;
    return a->ok;
}

/* ARB_texture_storage: INVALID_VALUE if width, height or levels is less than 1, or (cube map)
 * width and height differ; INVALID_OPERATION if levels > floor(log2(max(width, height))) + 1,
 * if the default texture is bound, or if the texture is already immutable. */
static GLenum storage_error(struct cs_context *c, GLsizei levels, GLsizei w, GLsizei h)
{
    if (levels < 1 || w < 1 || h < 1 || w != h || w > emu(c)->max_cube_size)
        return GL_INVALID_VALUE;
    if (levels > floor_log2(w) + 1)
        return GL_INVALID_OPERATION;
    return 0;
}

static void cube_storage(struct cs_context *c, struct storage_call *a)
{
    GLenum err = storage_error(c, a->levels, a->w, a->h);
    struct cs_emu_texture *x;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = err ? NULL : emu_bound_cube(c, &x);
    if (!err && t && (!t->name || t->immutable))
        err = GL_INVALID_OPERATION;
    if (err) {
        emu_error(c, err, "glTexStorage2D(GL_TEXTURE_CUBE_MAP)");
    } else if (!t) {
        emu_oom(c, "glTexStorage2D");
    } else {
        emu_with_faces(c, x, 0x3f, face_storage, a);
        if (a->ok) {
            cs_texture_set_storage(t, a->levels, a->w, a->h, 1, a->ifmt);
            emu_cube_changed(c, t);
        }
    }
    pthread_mutex_unlock(&c->share->lock);
}

static void GLAPIENTRY emu_glTexStorage2D(GLenum target, GLsizei levels, GLenum ifmt, GLsizei w,
                                          GLsizei h)
{
    struct cs_context *c = cs_ctx();
    int face;
    struct emu_proxy_cmd cmd = { .kind = EMU_PROXY_STORAGE, .level = levels,
                                 .internal_format = (GLint)ifmt, .width = w, .height = h };
    switch (emu_cube_enum_of(target, &face)) {
    case EMU_CUBE_MAP: cube_storage(c, &(struct storage_call){ levels, ifmt, w, h, false }); return;
    case EMU_CUBE_PROXY:
        if (levels < 1 || w < 1 || h < 1) {
            emu_error(c, GL_INVALID_VALUE, "glTexStorage2D(proxy)");
            return;
        }
        if (levels > floor_log2(w > h ? w : h) + 1) {
            emu_error(c, GL_INVALID_OPERATION, "glTexStorage2D(proxy)");
            return;
        }
        emu_proxy_cube(c, &cmd, w == h && w <= emu(c)->max_cube_size);
        return;
    case EMU_CUBE_FACE:
    case EMU_CUBE_ARRAY: emu_error(c, GL_INVALID_ENUM, "glTexStorage2D(target)"); return;
    case EMU_NOT_CUBE: break;
    }
    if (target != GL_PROXY_TEXTURE_2D) {
        c->host->glTexStorage2D(target, levels, ifmt, w, h);
        return;
    }
    cs_stash_host_error(c);
    c->host->glTexStorage2D(target, levels, ifmt, w, h);
    if (!cs_host_error_after(c))
        emu_proxy2d_record(c, &cmd);
}

static bool face_mipmap(struct cs_context *c, int face, void *arg)
{
    bool *ok = arg;
    cs_stash_host_error(c);
    c->host->glGenerateMipmap(GL_TEXTURE_2D);
    *ok = cs_host_error_after(c) == 0;
    return *ok;
}

/* GL 3.0, 3.8.8: "If target is TEXTURE_CUBE_MAP, and the texture object is not cube complete,
 * the error INVALID_OPERATION is generated." */
static void cube_mipmap(struct cs_context *c)
{
    struct cs_emu_texture *x;
    struct cs_tex_image img[6][CS_MAX_LEVELS];
    struct cs_tex_desc d;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_bound_cube(c, &x);
    if (!t) {
        emu_oom(c, "glGenerateMipmap");
    } else {
        emu_tex_desc(t, img, &d);
        bool ok = false;
        if (!cs_cube_complete(d.images, d.num_levels, d.base_level))
            emu_error(c, GL_INVALID_OPERATION, "glGenerateMipmap(not cube complete)");
        else
            emu_with_faces(c, x, 0x3f, face_mipmap, &ok);
        if (ok) {
            cs_texture_generate_mipmap(t);
            emu_cube_changed(c, t);
        }
    }
    pthread_mutex_unlock(&c->share->lock);
}

static void GLAPIENTRY emu_glGenerateMipmap(GLenum target)
{
    struct cs_context *c = cs_ctx();
    int k = param_target(c, target, "glGenerateMipmap(target)");
    if (k > 0)
        cube_mipmap(c);
    else if (k == 0)
        c->host->glGenerateMipmap(target);
}

/* ---------------------------------------------------------------------------------------- */
/* Commands that take no cube target under emulation: a cube enum there is INVALID_ENUM, and
 * it never reaches the host. */

#define GUARD(name)                                                                          \
    static void GLAPIENTRY emu_##name CS_PARAMS_##name                                       \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        int face;                                                                            \
        if (emu_cube_enum_of(target, &face) != EMU_NOT_CUBE)                                 \
            emu_error(c, GL_INVALID_ENUM, #name "(target)");                             \
        else                                                                                 \
            c->host->name CS_ARGS_##name;                                                    \
    }
GUARD(glTexImage1D)
GUARD(glTexImage3D)
GUARD(glTexSubImage1D)
GUARD(glTexSubImage3D)
GUARD(glCopyTexImage1D)
GUARD(glCopyTexSubImage1D)
GUARD(glCopyTexSubImage3D)
GUARD(glCompressedTexImage1D)
GUARD(glCompressedTexImage3D)
GUARD(glTexStorage1D)
GUARD(glTexStorage3D)

/* ---------------------------------------------------------------------------------------- */
/* Framebuffer attachments: a face is attached as its host 2D texture. */

/* The host name for attaching program texture `name` as a non-cube texture; false (with the
 * error set) when the name is not a texture object or names a cube map. */
static bool attach_name(struct cs_context *c, GLuint name, GLuint *host, const char *caller)
{
    *host = 0;
    if (!name)
        return true;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_texture_object(c, name);
    struct cs_emu_texture *x = t ? cs_emu_texture(c, t) : NULL;
    bool ok = x && t->target != CS_TARGET_CUBE;
    if (ok)
        *host = x->host_name;
    pthread_mutex_unlock(&c->share->lock);
    if (!ok)
        emu_error(c, GL_INVALID_OPERATION, caller);
    return ok;
}

/* The face host texture of cube map `name` at `face`, or false with the error set. */
static bool attach_face(struct cs_context *c, GLuint name, int face, GLint level, GLuint *host,
                        const char *caller)
{
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_texture_object(c, name);
    struct cs_emu_texture *x = t && t->target == CS_TARGET_CUBE ? cs_emu_texture(c, t) : NULL;
    if (x)
        *host = x->face_host[face];
    pthread_mutex_unlock(&c->share->lock);
    if (!x)
        emu_error(c, GL_INVALID_OPERATION, caller);
    else if (!emu_cube_level_ok(c, level))
        emu_error(c, GL_INVALID_VALUE, caller);
    return x && emu_cube_level_ok(c, level);
}

static void GLAPIENTRY emu_glFramebufferTexture2D(GLenum target, GLenum attachment,
                                                  GLenum textarget, GLuint texture, GLint level)
{
    struct cs_context *c = cs_ctx();
    const char *caller = "glFramebufferTexture2D";
    int face;
    GLuint host = 0;
    enum emu_cube_enum k = emu_cube_enum_of(textarget, &face);
    if (k == EMU_CUBE_FACE) {
        if (!texture || attach_face(c, texture, face, level, &host, caller))
            c->host->glFramebufferTexture2D(target, attachment, GL_TEXTURE_2D, host, level);
    } else if (k != EMU_NOT_CUBE) {
        emu_error(c, GL_INVALID_ENUM, caller);
    } else if (attach_name(c, texture, &host, caller)) {
        c->host->glFramebufferTexture2D(target, attachment, textarget, host, level);
    }
}

static void GLAPIENTRY emu_glFramebufferTexture1D(GLenum target, GLenum attachment,
                                                  GLenum textarget, GLuint texture, GLint level)
{
    struct cs_context *c = cs_ctx();
    int face;
    GLuint host;
    if (emu_cube_enum_of(textarget, &face) != EMU_NOT_CUBE)
        emu_error(c, GL_INVALID_ENUM, "glFramebufferTexture1D");
    else if (attach_name(c, texture, &host, "glFramebufferTexture1D"))
        c->host->glFramebufferTexture1D(target, attachment, textarget, host, level);
}

static void GLAPIENTRY emu_glFramebufferTexture3D(GLenum target, GLenum attachment,
                                                  GLenum textarget, GLuint texture, GLint level,
                                                  GLint zoffset)
{
    struct cs_context *c = cs_ctx();
    int face;
    GLuint host;
    if (emu_cube_enum_of(textarget, &face) != EMU_NOT_CUBE)
        emu_error(c, GL_INVALID_ENUM, "glFramebufferTexture3D");
    else if (attach_name(c, texture, &host, "glFramebufferTexture3D"))
        c->host->glFramebufferTexture3D(target, attachment, textarget, host, level, zoffset);
}

static bool is_cube_name(struct cs_context *c, GLuint name)
{
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_texture_object(c, name);
    bool cube = t && t->target == CS_TARGET_CUBE;
    pthread_mutex_unlock(&c->share->lock);
    return cube;
}

/* A cube map's layer is its face (GL 4.x; Mesa 22.3 accepts it in compatibility profiles). */
static void GLAPIENTRY emu_glFramebufferTextureLayer(GLenum target, GLenum attachment,
                                                     GLuint texture, GLint level, GLint layer)
{
    struct cs_context *c = cs_ctx();
    const char *caller = "glFramebufferTextureLayer";
    GLuint host;
    if (texture && is_cube_name(c, texture)) {
        if (layer < 0 || layer > 5)
            emu_error(c, GL_INVALID_VALUE, caller);
        else if (attach_face(c, texture, layer, level, &host, caller))
            c->host->glFramebufferTexture2D(target, attachment, GL_TEXTURE_2D, host, level);
    } else if (attach_name(c, texture, &host, caller)) {
        c->host->glFramebufferTextureLayer(target, attachment, host, level, layer);
    }
}

static void GLAPIENTRY emu_glFramebufferTexture(GLenum target, GLenum attachment, GLuint texture,
                                                GLint level)
{
    struct cs_context *c = cs_ctx();
    GLuint host;
    if (texture && is_cube_name(c, texture)) {
        cs_error_once("layered-cube", "glFramebufferTexture: layered rendering into an emulated "
                      "cube map is not supported (CUBESHIM_BACKEND=native supports it)");
        emu_error(c, GL_INVALID_OPERATION, "glFramebufferTexture(cube map)");
    } else if (attach_name(c, texture, &host, "glFramebufferTexture")) {
        c->host->glFramebufferTexture(target, attachment, host, level);
    }
}

/* OBJECT_NAME of a texture attachment is the program's name; TEXTURE_CUBE_MAP_FACE is the
 * face whose host texture is attached.  The host judges the query itself through the same
 * query of TEXTURE_LEVEL, which is valid exactly when TEXTURE_CUBE_MAP_FACE is. */
static void GLAPIENTRY emu_glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment,
                                                                 GLenum pname, GLint *params)
{
    struct cs_context *c = cs_ctx();
    const struct cs_host *h = c->host;
    bool name = pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME;
    if (!params || (!name && pname != GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE)) {
        h->glGetFramebufferAttachmentParameteriv(target, attachment, pname, params);
        return;
    }
    GLint type = GL_NONE, object = 0, level;
    cs_stash_host_error(c);
    h->glGetFramebufferAttachmentParameteriv(target, attachment,
                                             name ? pname : GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL,
                                             name ? &object : &level);
    if (cs_host_error_after(c))
        return;
    h->glGetFramebufferAttachmentParameteriv(target, attachment,
                                             GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (!name)
        h->glGetFramebufferAttachmentParameteriv(target, attachment,
                                                 GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &object);
    int face = -1;
    GLuint program = type == GL_TEXTURE ? emu_program_name_of_host(c, (GLuint)object, &face) : 0;
    if (name)
        *params = type == GL_TEXTURE ? (GLint)program : object;
    else
        *params = face >= 0 ? (GLint)cs_cube_face_target(face) : GL_NONE;
}

/* ---------------------------------------------------------------------------------------- */

void emu_api_param_install(struct cs_context *c, struct cs_dispatch *d)
{
    const struct cs_host *h = c->host;
#define HOOK(name) do { if (h->name) d->name = emu_##name; } while (0)
    HOOK(glTexImage1D);
    HOOK(glTexImage3D);
    HOOK(glTexSubImage1D);
    HOOK(glTexSubImage3D);
    HOOK(glCopyTexImage1D);
    HOOK(glCopyTexSubImage1D);
    HOOK(glCopyTexSubImage3D);
    HOOK(glCompressedTexImage1D);
    HOOK(glCompressedTexImage3D);
    HOOK(glGenerateMipmap);
    HOOK(glTexStorage1D);
    HOOK(glTexStorage2D);
    HOOK(glTexStorage3D);
    HOOK(glTexParameteri);
    HOOK(glTexParameteriv);
    HOOK(glTexParameterf);
    HOOK(glTexParameterfv);
    HOOK(glTexParameterIiv);
    HOOK(glTexParameterIuiv);
    HOOK(glGetTexParameteriv);
    HOOK(glGetTexParameterfv);
    HOOK(glGetTexParameterIiv);
    HOOK(glGetTexParameterIuiv);
    HOOK(glFramebufferTexture1D);
    HOOK(glFramebufferTexture2D);
    HOOK(glFramebufferTexture3D);
    HOOK(glFramebufferTextureLayer);
    HOOK(glFramebufferTexture);
    HOOK(glGetFramebufferAttachmentParameteriv);
#undef HOOK
}
