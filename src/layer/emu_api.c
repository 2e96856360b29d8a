/* SPDX-License-Identifier: MIT */
/** \file emu_api.c — under emulation the layer answers for the host: objects, enables, texgen, queries.
 *
 * Between draws the host holds the program's state minus everything cube: on each unit the
 * program's 1D/2D/3D enables and bindings (under host names), its texgen enables, and those
 * texgen modes the host knows (a coordinate set to REFLECTION_MAP or NORMAL_MAP keeps the last
 * host-valid mode on the host).  Cube enables, cube bindings, cube texgen modes and the cube
 * queries live in the shadow state only; texture names are the program's, looked up in the
 * shadow table of the share group.  The images and parameters half is emu_api_image.c.
 */
#include "emu_internal.h"
#include "emu_geom.h"

#include <stdlib.h>
#include <string.h>


static struct cs_emu_context *emu(struct cs_context *c) { return cs_emu(c); }

/* ---------------------------------------------------------------------------------------- */
/* Errors and strings */

/* GL 1.3, 2.5: "When an error occurs, the error flag is set to the appropriate error code
 * value.  No other errors are recorded until GetError is called".  The layer's pending error
 * is the flag's value when it has one; errors the host recorded after it are dropped. */
static GLenum GLAPIENTRY emu_glGetError(void)
{
    struct cs_context *c = cs_ctx();
    if (!c->error)
        return c->host->glGetError();
    GLenum err = c->error;
    c->error = 0;
    for (int i = 0; i < 8 && c->host->glGetError(); i++)
        ;
    return err;
}

/* ---------------------------------------------------------------------------------------- */
/* State queries */

/* The program name bound to a host-only target, or to 1D/2D/3D beyond the shadow's units:
 * the host's answer is a host name.  Returns false when the host refused the query. */
static bool host_binding(struct cs_context *c, GLenum pname, GLint64 *v)
{
    GLint host = 0;
    int face;
    cs_stash_host_error(c);
    c->host->glGetIntegerv(pname, &host);
    if (cs_host_error_after(c))
        return false;
    *v = emu_program_name_of_host(c, (GLuint)host, &face);
    return true;
}

/* What the layer answers of glGet*(pname): 1 value, 0 = ask the host, -1 = error recorded. */
static int get_answer(struct cs_context *c, GLenum pname, GLint64 *v)
{
    struct cs_emu_context *e = emu(c);
    struct cs_unit *u = emu_active_unit(c);
    GLint list_value;
    int t;
    if (cs_emu_list_get(c, pname, &list_value)) {
        *v = list_value;                   /* GL_LIST_INDEX, GL_LIST_MODE, GL_LIST_BASE */
        return 1;
    }
    switch (pname) {
    case GL_TEXTURE_CUBE_MAP:
        *v = u && c->st.active_unit < e->ff_units && (u->enabled & CS_BIT(CS_TARGET_CUBE));
        return 1;
    case GL_TEXTURE_BINDING_CUBE_MAP:
        *v = emu_cube_of_unit(c, c->st.active_unit)->name;
        return 1;
    case GL_MAX_CUBE_MAP_TEXTURE_SIZE: *v = e->max_cube_size; return 1;
    case GL_TEXTURE_CUBE_MAP_SEAMLESS: *v = e->seamless; return 1;
    case GL_TEXTURE_BINDING_CUBE_MAP_ARRAY: *v = 0; return 1;   /* no cube map arrays here */
    case GL_TEXTURE_BINDING_1D: t = CS_TARGET_1D; break;
    case GL_TEXTURE_BINDING_2D: t = CS_TARGET_2D; break;
    case GL_TEXTURE_BINDING_3D: t = CS_TARGET_3D; break;
    case GL_TEXTURE_BINDING_RECTANGLE:
    case GL_TEXTURE_BINDING_1D_ARRAY:
    case GL_TEXTURE_BINDING_2D_ARRAY:
    case GL_TEXTURE_BINDING_BUFFER:
    case GL_TEXTURE_BINDING_2D_MULTISAMPLE:
    case GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY:
        return host_binding(c, pname, v) ? 1 : -1;
    case GL_NUM_EXTENSIONS:
        if (c->info.ext_listed)
            return 0;
        *v = cs_host_num_extensions(c) + 1;
        return 1;
    default: return 0;
    }
    if (!u)
        return host_binding(c, pname, v) ? 1 : -1;
    *v = u->bound[t] ? u->bound[t]->name : 0;
    return 1;
}

static void GLAPIENTRY emu_glGetIntegerv(GLenum pname, GLint *params)
{
    struct cs_context *c = cs_ctx();
    GLint64 v;
    int n = params ? get_answer(c, pname, &v) : 0;
    if (n > 0)
        *params = (GLint)v;
    else if (n == 0)
        c->host->glGetIntegerv(pname, params);
}

static void GLAPIENTRY emu_glGetInteger64v(GLenum pname, GLint64 *params)
{
    struct cs_context *c = cs_ctx();
    GLint64 v;
    int n = params ? get_answer(c, pname, &v) : 0;
    if (n > 0)
        *params = v;
    else if (n == 0)
        c->host->glGetInteger64v(pname, params);
}

/* GL 1.3, 6.1.2: "If GetBooleanv is called, a floating-point or integer value is converted to
 * FALSE if and only if it is zero". */
static void GLAPIENTRY emu_glGetBooleanv(GLenum pname, GLboolean *params)
{
    struct cs_context *c = cs_ctx();
    GLint64 v;
    int n = params ? get_answer(c, pname, &v) : 0;
    if (n > 0)
        *params = v ? GL_TRUE : GL_FALSE;
    else if (n == 0)
        c->host->glGetBooleanv(pname, params);
}

static void GLAPIENTRY emu_glGetFloatv(GLenum pname, GLfloat *params)
{
    struct cs_context *c = cs_ctx();
    GLint64 v;
    int n = params ? get_answer(c, pname, &v) : 0;
    if (n > 0)
        *params = (GLfloat)v;
    else if (n == 0)
        c->host->glGetFloatv(pname, params);
}

static void GLAPIENTRY emu_glGetDoublev(GLenum pname, GLdouble *params)
{
    struct cs_context *c = cs_ctx();
    GLint64 v;
    int n = params ? get_answer(c, pname, &v) : 0;
    if (n > 0)
        *params = (GLdouble)v;
    else if (n == 0)
        c->host->glGetDoublev(pname, params);
}

/* ---------------------------------------------------------------------------------------- */
/* Enables and the active unit */

/* Texture enables exist on the fixed-function units only; beyond them the host ignores
 * Enable(TEXTURE_2D) (Mesa 22.3, measured), and the layer does the same with the cube map. */
static bool ff_unit(struct cs_context *c)
{
    return c->st.active_unit < emu(c)->ff_units;
}

static void set_shadow_enable(struct cs_context *c, GLenum cap, bool on)
{
    bool tracked;
    if (!ff_unit(c) || cs_state_is_enabled(&c->st, cap, &tracked) == on)
        return;
    cs_state_enable(&c->st, cap, on);
    c->st.serial++;
}

static void enable(GLenum cap, bool on)
{
    struct cs_context *c = cs_ctx();
    switch (cap) {
    case GL_TEXTURE_CUBE_MAP:
        /* EXT_texture_cube_map, 3.8.10: enabled "using the generic Enable and Disable
         * commands ... with the symbolic constant ... TEXTURE_CUBE_MAP_EXT". */
        set_shadow_enable(c, cap, on);
        return;
    case GL_TEXTURE_CUBE_MAP_SEAMLESS:
        emu(c)->seamless = on;
        return;
    case GL_TEXTURE_1D:
    case GL_TEXTURE_2D:
    case GL_TEXTURE_3D:
    case GL_TEXTURE_GEN_S:
    case GL_TEXTURE_GEN_T:
    case GL_TEXTURE_GEN_R:
    case GL_TEXTURE_GEN_Q:
        (on ? c->host->glEnable : c->host->glDisable)(cap);
        set_shadow_enable(c, cap, on);
        return;
    default:
        (on ? c->host->glEnable : c->host->glDisable)(cap);
    }
}

static void GLAPIENTRY emu_glEnable(GLenum cap) { enable(cap, true); }
static void GLAPIENTRY emu_glDisable(GLenum cap) { enable(cap, false); }

static GLboolean GLAPIENTRY emu_glIsEnabled(GLenum cap)
{
    struct cs_context *c = cs_ctx();
    if (cap == GL_TEXTURE_CUBE_MAP) {
        bool tracked;
        return ff_unit(c) && cs_state_is_enabled(&c->st, cap, &tracked);
    }
    if (cap == GL_TEXTURE_CUBE_MAP_SEAMLESS)
        return emu(c)->seamless;
    return c->host->glIsEnabled(cap);
}

/* GL 1.3, 2.7: "If ActiveTexture is called with a texture argument outside the range
 * TEXTURE0 ... the error INVALID_ENUM is generated"; the range is the host's. */
static void GLAPIENTRY emu_glActiveTexture(GLenum texture)
{
    struct cs_context *c = cs_ctx();
    if (texture < GL_TEXTURE0 || texture - GL_TEXTURE0 >= emu(c)->max_units) {
        emu_error(c, GL_INVALID_ENUM, "glActiveTexture");
        return;
    }
    c->host->glActiveTexture(texture);
    c->st.active_unit = texture - GL_TEXTURE0;
}

/* ---------------------------------------------------------------------------------------- */
/* Texture objects */

/* GL 1.3, 3.8.12: "GenTextures returns n previously unused texture object names"; like Mesa,
 * the next names above the highest one ever used. */
static void GLAPIENTRY emu_glGenTextures(GLsizei n, GLuint *names)
{
    struct cs_context *c = cs_ctx();
    struct cs_emu_context *e = emu(c);
    if (n < 0) {
        emu_error(c, GL_INVALID_VALUE, "glGenTextures(n < 0)");
        return;
    }
    pthread_mutex_lock(&c->share->lock);
    for (GLsizei i = 0; names && i < n; i++) {
        GLuint name = e->share ? e->share->max_name + 1 : 1;
        while (!name || cs_texture_lookup(&c->share->textures, name))
            name++;
        if (!cs_texture_get(&c->share->textures, name)) {
            emu_error(c, GL_OUT_OF_MEMORY, "glGenTextures");
            break;
        }
        emu_share_name_used(e, name);
        names[i] = name;
    }
    pthread_mutex_unlock(&c->share->lock);
}

static bool host_only_target(GLenum target)
{
    switch (target) {
    case GL_TEXTURE_RECTANGLE:
    case GL_TEXTURE_1D_ARRAY:
    case GL_TEXTURE_2D_ARRAY:
    case GL_TEXTURE_BUFFER:
    case GL_TEXTURE_2D_MULTISAMPLE:
    case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
        return true;
    default:
        return false;
    }
}

/* Targets the shadow does not track: the object is the host's, under a host name. */
static void bind_host_only(struct cs_context *c, GLenum target, GLuint name)
{
    if (!name || !host_only_target(target)) {
        c->host->glBindTexture(target, name);
        return;
    }
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = cs_texture_get(&c->share->textures, name);
    struct emu_tex *x = t ? (struct emu_tex *)cs_emu_texture(c, t) : NULL;
    emu_share_name_used(emu(c), name);
    if (!x) {
        emu_error(c, GL_OUT_OF_MEMORY, "glBindTexture");
    } else if (t->target >= 0 || (x->host_target && x->host_target != target)) {
        emu_error(c, GL_INVALID_OPERATION, "glBindTexture(name of another target)");
    } else {
        cs_stash_host_error(c);
        if (!x->host_target)
            c->host->glGenTextures(1, &x->pub.host_name);
        c->host->glBindTexture(target, x->pub.host_name);
        if (cs_host_error_after(c) == 0)
            x->host_target = target;
    }
    pthread_mutex_unlock(&c->share->lock);
}

static void bind_unit(struct cs_context *c, enum cs_target t, struct cs_texture *tex)
{
    struct cs_emu_context *e = emu(c);
    unsigned u = c->st.active_unit;
    if (!tex)
        tex = c->st.defaults[t];
    if (u < CS_MAX_UNITS) {
        cs_state_bind_unit_to(&c->st.unit[u], t, tex);
    } else if (t == CS_TARGET_CUBE && e->cube_hi && u < e->max_units) {
        cs_texture_ref(tex);
        cs_texture_unref(e->cube_hi[u - CS_MAX_UNITS]);
        e->cube_hi[u - CS_MAX_UNITS] = tex;
    }
    c->st.serial++;
}

/* EXT_texture_cube_map, 3.8.8: "If the new texture object is bound to TEXTURE_1D, TEXTURE_2D,
 * TEXTURE_3D, or TEXTURE_CUBE_MAP_EXT, it remains a one-, two-, three-dimensional, or cube map
 * texture until it is deleted."  Binding it to another target: INVALID_OPERATION (GL 1.3,
 * 3.8.12).  Cube bindings stay in the layer; the others go to the host under host names. */
static void GLAPIENTRY emu_glBindTexture(GLenum target, GLuint name)
{
    struct cs_context *c = cs_ctx();
    int face;
    enum emu_cube_enum k = emu_cube_enum_of(target, &face);
    if (k != EMU_NOT_CUBE && k != EMU_CUBE_MAP) {
        emu_error(c, GL_INVALID_ENUM, "glBindTexture(target)");
        return;
    }
    int t = cs_target_of(target, &face);
    if (t < 0) {
        bind_host_only(c, target, name);
        return;
    }
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *tex = name ? cs_texture_get(&c->share->textures, name) : NULL;
    struct emu_tex *x = emu_tex_of(tex);
    emu_share_name_used(emu(c), name);
    if (name && !tex) {
        emu_error(c, GL_OUT_OF_MEMORY, "glBindTexture");
    } else if (tex && ((tex->target >= 0 && tex->target != t) ||
                       (tex->target < 0 && x && x->host_target))) {
        emu_error(c, GL_INVALID_OPERATION, "glBindTexture(name of another target)");
    } else {
        if (tex)
            cs_texture_set_target(tex, (enum cs_target)t);
        cs_emu_texture(c, tex ? tex : c->st.defaults[t]);   /* host objects exist from now */
        bind_unit(c, (enum cs_target)t, tex);
        if (t != CS_TARGET_CUBE)
            c->host->glBindTexture(target, emu_host_name(c, tex));
    }
    pthread_mutex_unlock(&c->share->lock);
    emu_share_reap(c);
}

/* The host bindings of a deleted texture in this context go back to 0, as the spec's do. */
static void unbind_here(struct cs_context *c, struct cs_texture *t)
{
    struct cs_emu_context *e = emu(c);
    struct emu_tex *x = emu_tex_of(t);
    bool moved = false;
    for (unsigned u = 0; x && x->host_target && t->target != CS_TARGET_CUBE && u < CS_MAX_UNITS;
         u++) {
        if (t->target < 0 || c->st.unit[u].bound[t->target] != t)
            continue;
        if (c->info.multitexture)
            c->host->glActiveTexture(GL_TEXTURE0 + u);
        c->host->glBindTexture(x->host_target, 0);
        moved = true;
    }
    if (moved && c->info.multitexture)
        c->host->glActiveTexture(GL_TEXTURE0 + c->st.active_unit);
    cs_state_unbind_deleted(&c->st, t);
    for (unsigned u = CS_MAX_UNITS; e->cube_hi && u < e->max_units; u++) {
        if (e->cube_hi[u - CS_MAX_UNITS] == t) {
            e->cube_hi[u - CS_MAX_UNITS] = NULL;
            cs_texture_unref(t);
        }
    }
}

/* EXT_texture_cube_map, 3.8.8: "If a texture that is currently bound to one of the targets
 * TEXTURE_1D, TEXTURE_2D, TEXTURE_3D, or TEXTURE_CUBE_MAP_EXT is deleted, it is as though
 * BindTexture has been executed with the same <target> and <texture> zero."  (In this
 * context; another context that has it bound keeps it until it binds something else.) */
static void GLAPIENTRY emu_glDeleteTextures(GLsizei n, const GLuint *names)
{
    struct cs_context *c = cs_ctx();
    if (n < 0) {
        emu_error(c, GL_INVALID_VALUE, "glDeleteTextures(n < 0)");
        return;
    }
    pthread_mutex_lock(&c->share->lock);
    for (GLsizei i = 0; names && i < n; i++) {
        struct cs_texture *t = cs_map_remove(&c->share->textures.map, names[i]);
        if (!t)
            continue;
        t->named = false;
        cs_emu_lists_suspend(c);           /* never compiled: the host rebinds now */
        unbind_here(c, t);
        cs_emu_lists_resume(c);
        if (t->refcount == 1) {
            emu_texture_release(c, t, true);
            cs_texture_unref(t);
        } else {
            emu_share_add_zombie(c, t);
        }
    }
    c->share->generation++;
    c->st.serial++;
    pthread_mutex_unlock(&c->share->lock);
    emu_share_reap(c);
}

static GLboolean GLAPIENTRY emu_glIsTexture(GLuint name)
{
    struct cs_context *c = cs_ctx();
    pthread_mutex_lock(&c->share->lock);
    GLboolean r = emu_texture_object(c, name) != NULL;
    pthread_mutex_unlock(&c->share->lock);
    return r;
}

/* The host names standing for program texture `t`: six for a cube map, else one. */
static int host_names_of(struct cs_context *c, struct cs_texture *t, GLuint out[6])
{
    struct cs_emu_texture *x = cs_emu_texture(c, t);
    if (!x)
        return 0;
    if (t->target == CS_TARGET_CUBE) {
        memcpy(out, x->face_host, 6 * sizeof *out);
        return 6;
    }
    out[0] = x->host_name;
    return 1;
}

/* GL 1.3, 3.8.13: "If any of the names in textures is zero or does not name a texture, then
 * FALSE is returned, the error INVALID_VALUE is generated, and the contents of residences are
 * indeterminate."  A cube map is resident when its six faces are. */
static bool resident(struct cs_context *c, GLsizei n, const GLuint *names, GLboolean *mine)
{
    for (GLsizei i = 0; i < n; i++)
        if (!emu_texture_object(c, names[i]))
            return false;
    for (GLsizei i = 0; i < n; i++) {
        GLuint host[6];
        GLboolean res[6];
        int k = host_names_of(c, emu_texture_object(c, names[i]), host);
        mine[i] = !k || c->host->glAreTexturesResident(k, host, res);
        for (int j = 0; !mine[i] && j < k && res[j]; j++)
            mine[i] = j == k - 1;
    }
    return true;
}

static GLboolean GLAPIENTRY emu_glAreTexturesResident(GLsizei n, const GLuint *names,
                                                       GLboolean *residences)
{
    struct cs_context *c = cs_ctx();
    if (n < 0 || (n > 0 && (!names || !residences))) {
        emu_error(c, GL_INVALID_VALUE, "glAreTexturesResident");
        return GL_FALSE;
    }
    GLboolean *mine = calloc((size_t)n + 1, sizeof *mine);
    GLboolean all = GL_FALSE;
    pthread_mutex_lock(&c->share->lock);
    if (!mine) {
        emu_error(c, GL_OUT_OF_MEMORY, "glAreTexturesResident");
    } else if (!resident(c, n, names, mine)) {
        emu_error(c, GL_INVALID_VALUE, "glAreTexturesResident(not a texture)");
    } else {
        all = GL_TRUE;
        for (GLsizei i = 0; i < n; i++)
            all = all && mine[i];
        /* "If all textures are resident ... the contents of residences is undisturbed." */
        if (!all)
            memcpy(residences, mine, (size_t)n * sizeof *mine);
    }
    pthread_mutex_unlock(&c->share->lock);
    free(mine);
    return all;
}

/* GL 1.3, 3.8.13: "If a name ... does not name a texture object, it is silently ignored."
 * Ignoring zero too, as the default textures have no priority to set here. */
static void GLAPIENTRY emu_glPrioritizeTextures(GLsizei n, const GLuint *names,
                                                const GLclampf *priorities)
{
    struct cs_context *c = cs_ctx();
    if (n < 0) {
        emu_error(c, GL_INVALID_VALUE, "glPrioritizeTextures(n < 0)");
        return;
    }
    if (!names || !priorities)
        return;
    pthread_mutex_lock(&c->share->lock);
    for (GLsizei i = 0; i < n; i++) {
        struct cs_texture *t = emu_texture_object(c, names[i]);
        GLuint host[6];
        GLclampf prio[6];
        int k = t ? host_names_of(c, t, host) : 0;
        for (int j = 0; j < k; j++)
            prio[j] = priorities[i];
        if (k)
            c->host->glPrioritizeTextures(k, host, prio);
    }
    pthread_mutex_unlock(&c->share->lock);
}

/* ---------------------------------------------------------------------------------------- */
/* Texgen modes */

/* TexGen(coord, TEXTURE_GEN_MODE, mode): validated by src/core; the cube modes stay in the
 * shadow, the others go to the host too.  Returns true when the call goes to the host. */
static bool texgen_mode(struct cs_context *c, GLenum coord, GLenum pname, GLint mode,
                        bool vector, const char *caller)
{
    if (pname != GL_TEXTURE_GEN_MODE)
        return true;
    /* GL 2.0, 2.11.4 (and Mesa): texgen exists on units below MAX_TEXTURE_COORDS only. */
    if (!ff_unit(c)) {
        emu_error(c, GL_INVALID_OPERATION, caller);
        return false;
    }
    /* EXT_texture_cube_map, 2.10.4: "Calling TexGen with a <coord> of Q when <pname>
     * indicates REFLECTION_MAP_EXT generates the error INVALID_ENUM." */
    GLenum err = cs_texgen_error(coord, pname, (unsigned)mode, vector);
    if (err) {
        emu_error(c, err, caller);
        return false;
    }
    struct cs_unit *u = emu_active_unit(c);
    if (u->gen_mode[coord - GL_S] != (GLenum)mode) {
        cs_state_texgen_mode(&c->st, coord, (GLenum)mode);
        c->st.serial++;
    }
    return mode != GL_REFLECTION_MAP && mode != GL_NORMAL_MAP;
}

#define TEXGEN_SCALAR(sfx, type)                                                             \
    static void GLAPIENTRY emu_glTexGen##sfx(GLenum coord, GLenum pname, type param)          \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        if (texgen_mode(c, coord, pname, (GLint)param, false, "glTexGen" #sfx))              \
            c->host->glTexGen##sfx(coord, pname, param);                                     \
    }
#define TEXGEN_VECTOR(sfx, type)                                                             \
    static void GLAPIENTRY emu_glTexGen##sfx(GLenum coord, GLenum pname, const type *params)  \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        if (params && texgen_mode(c, coord, pname, (GLint)params[0], true, "glTexGen" #sfx)) \
            c->host->glTexGen##sfx(coord, pname, params);                                    \
    }
TEXGEN_SCALAR(i, GLint)
TEXGEN_SCALAR(f, GLfloat)
TEXGEN_SCALAR(d, GLdouble)
TEXGEN_VECTOR(iv, GLint)
TEXGEN_VECTOR(fv, GLfloat)
TEXGEN_VECTOR(dv, GLdouble)

/* TEXTURE_GEN_MODE is answered from the shadow (the host may hold an older mode). */
static bool gen_mode_query(struct cs_context *c, GLenum coord, GLenum pname, GLenum *mode)
{
    if (pname != GL_TEXTURE_GEN_MODE || coord < GL_S || coord > GL_Q || !ff_unit(c))
        return false;
    *mode = emu_active_unit(c)->gen_mode[coord - GL_S];
    return true;
}

#define GET_TEXGEN(sfx, type)                                                                \
    static void GLAPIENTRY emu_glGetTexGen##sfx(GLenum coord, GLenum pname, type *params)     \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        GLenum mode;                                                                         \
        if (params && gen_mode_query(c, coord, pname, &mode))                                \
            *params = (type)mode;                                                            \
        else                                                                                 \
            c->host->glGetTexGen##sfx(coord, pname, params);                                 \
    }
GET_TEXGEN(iv, GLint)
GET_TEXGEN(fv, GLfloat)
GET_TEXGEN(dv, GLdouble)

/* ---------------------------------------------------------------------------------------- */
/* Attribute stack: the host keeps its own (depth and errors are its); the shadow mirrors the
 * cube enable, cube binding, texgen modes and active unit of each frame it accepted, and the
 * bound cube objects' parameters (emu_cube_params_push). */

static void GLAPIENTRY emu_glPushAttrib(GLbitfield mask)
{
    struct cs_context *c = cs_ctx();
    cs_stash_host_error(c);
    c->host->glPushAttrib(mask);
    if (cs_host_error_after(c) != 0)
        return;
    if (cs_state_push_attrib(&c->st, mask))
        emu_cube_params_push(c, mask);
    else
        cs_error_once("attrib-depth", "glPushAttrib: the layer's attribute stack (%d) is "
                      "shallower than the host's; cube-map state of deeper frames is lost",
                      CS_MAX_ATTRIB_DEPTH);
}

/* Mesa 22.3 (llvmpipe and softpipe): after glPopAttrib has restored the current values
 * (CURRENT_BIT), a glDrawArrays without the matching array can still draw with the value set
 * before the pop, though glGetFloatv reports the restored one; immediate mode sees the right
 * one.  The layer draws from client arrays, so it sets the restored values again (regress/
 * clip-popattrib-current-colour, seed 6973). */
static void reissue_current(struct cs_context *c)
{
    struct cs_geom *g = cs_geom(c);
    if (!g)
        return;
    struct cs_emu_vertex cur;
    cs_emu_lists_suspend(c);
    cs_geom_query_current(c, g, &cur);
    unsigned attrs = CS_ATTR_NORMAL | CS_ATTR_COLOR | CS_ATTR_SECONDARY | CS_ATTR_FOG |
                     CS_ATTR_EDGE | (((1u << g->nunits) - 1) * CS_ATTR_TEX0);
    cs_geom_restore_current(c, g, &cur, attrs);
    cs_emu_lists_resume(c);
}

/* The cube a popped frame binds again, when the one it saved was deleted since.  GL 1.3,
 * table 6.15: TEXTURE_BINDING_CUBE_MAP is in the texture attribute group, a name: restoring it
 * is binding that name, as Mesa does (its PopAttrib binds the saved name, then sets the saved
 * parameters on what is bound).  3.8.12: "If the texture name is unused ... a new texture
 * object is created", empty, with the saved parameters; a name since bound to another target
 * cannot be bound to this one (INVALID_OPERATION, which Mesa's pop drops), so the binding of
 * the moment stays (seeds 860 2740 8536). */
static struct cs_texture *rebound_cube(struct cs_context *c, GLuint name, struct cs_texture *now)
{
    struct cs_texture *t = cs_texture_get(&c->share->textures, name);
    struct emu_tex *x = emu_tex_of(t);
    emu_share_name_used(emu(c), name);
    if (!t || (t->target >= 0 && t->target != CS_TARGET_CUBE) ||
        (t->target < 0 && x && x->host_target))
        return now;
    cs_texture_set_target(t, CS_TARGET_CUBE);
    cs_emu_texture(c, t);                  /* host objects exist from now */
    return t;
}

static void rebind_deleted_cubes(struct cs_context *c)
{
    int d = c->st.attrib_depth;
    if (d <= 0 || !c->st.attrib || !(c->st.attrib[d - 1].mask & GL_TEXTURE_BIT))
        return;
    struct cs_attrib_frame *f = &c->st.attrib[d - 1];
    pthread_mutex_lock(&c->share->lock);
    for (unsigned u = 0; u < CS_MAX_UNITS; u++) {
        struct cs_texture *saved = f->unit[u].bound[CS_TARGET_CUBE];
        if (!saved || !saved->name || saved->named)
            continue;
        struct cs_texture *t = rebound_cube(c, saved->name, c->st.unit[u].bound[CS_TARGET_CUBE]);
        emu_cube_params_retarget(c, saved, t);
        cs_state_bind_unit_to(&f->unit[u], CS_TARGET_CUBE, t);
    }
    unsigned nhi;                         /* and beyond the shadow's units */
    struct cs_texture **hi = emu_cube_params_hi(c, &nhi);
    for (unsigned i = 0; i < nhi; i++) {
        struct cs_texture *saved = hi[i];
        if (!saved || !saved->name || saved->named)
            continue;
        struct cs_texture *t = rebound_cube(c, saved->name, emu(c)->cube_hi[i]);
        emu_cube_params_retarget(c, saved, t);
        cs_texture_ref(t);
        cs_texture_unref(saved);
        hi[i] = t;
    }
    pthread_mutex_unlock(&c->share->lock);
}

/* The same for a 1D, 2D or 3D texture, whose binding is the host's too.  The host's pop has
 * bound the deleted object's host name again (the layer keeps that object while a frame holds
 * it) and set the saved parameters on it.  The program's name becomes a new, empty object of
 * the target with those parameters when it is unused now (or named, still without a target),
 * the live object when it is a texture of this target again (Mesa binds the name), and when it
 * is another target's the binding of the moment stays.  Without this, IsTexture said 0 where
 * the host says 1, and a later cube bind of the name succeeded. */
static struct cs_texture *rebound_other(struct cs_context *c, struct cs_texture *saved,
                                        enum cs_target tg, struct cs_texture *now, GLuint popped)
{
    int face;
    bool foreign = emu_program_name_of_host(c, popped, &face) != 0;
    pthread_mutex_lock(&c->share->lock);
    const struct emu_tex *old = emu_tex_of(saved);
    bool kept = old && old->pub.host_name == popped;     /* the deleted object's, reaped later */
    struct cs_texture *t = cs_texture_get(&c->share->textures, saved->name);
    struct emu_tex *x = emu_tex_of(t);
    emu_share_name_used(emu(c), saved->name);
    bool fresh = t && t->target < 0 && !(x && x->host_target);
    if (!t || (t->target >= 0 && t->target != (int)tg) || (t->target < 0 && !fresh))
        t = now;
    else
        cs_texture_set_target(t, tg);
    GLenum target = cs_target_enum(tg);
    GLuint host = emu_host_name(c, t ? t : c->st.defaults[tg]);   /* made now when fresh */
    pthread_mutex_unlock(&c->share->lock);
    if (t != now && popped && host)       /* Mesa sets them on what it bound by the name */
        emu_copy_tex_params(c, target, popped, host);
    c->host->glBindTexture(target, host);
    if (popped && popped != host && !foreign && !kept)
        c->host->glDeleteTextures(1, &popped);   /* Mesa's, for a name nobody stands for */
    return t;
}

static void rebind_deleted_others(struct cs_context *c)
{
    static const GLenum binding[] = { [CS_TARGET_1D] = GL_TEXTURE_BINDING_1D,
                                      [CS_TARGET_2D] = GL_TEXTURE_BINDING_2D,
                                      [CS_TARGET_3D] = GL_TEXTURE_BINDING_3D };
    int d = c->st.attrib_depth;
    if (d <= 0 || !c->st.attrib || !(c->st.attrib[d - 1].mask & GL_TEXTURE_BIT))
        return;
    struct cs_attrib_frame *f = &c->st.attrib[d - 1];
    unsigned nunits = c->st.nunits < CS_MAX_UNITS ? c->st.nunits : CS_MAX_UNITS;
    GLint active = GL_TEXTURE0;           /* the host's, as its pop restored it */
    if (c->info.multitexture)
        c->host->glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    unsigned at = (unsigned)(active - GL_TEXTURE0), host_at = at;
    for (unsigned u = 0; u < nunits; u++) {
        for (int tg = 0; tg < CS_TARGET_COUNT; tg++) {
            struct cs_texture *saved = f->unit[u].bound[tg];
            if (tg == CS_TARGET_CUBE || !saved || !saved->name || saved->named ||
                (tg == CS_TARGET_3D && c->info.major * 10 + c->info.minor < 12))
                continue;
            if (c->info.multitexture && u != at)
                c->host->glActiveTexture(GL_TEXTURE0 + (at = u));
            GLint popped = 0;
            c->host->glGetIntegerv(binding[tg], &popped);
            struct cs_texture *t = rebound_other(c, saved, (enum cs_target)tg,
                                                 c->st.unit[u].bound[tg], (GLuint)popped);
            pthread_mutex_lock(&c->share->lock);
            cs_state_bind_unit_to(&f->unit[u], (enum cs_target)tg, t);
            pthread_mutex_unlock(&c->share->lock);
        }
    }
    if (at != host_at)
        c->host->glActiveTexture(GL_TEXTURE0 + host_at);
}

static void GLAPIENTRY emu_glPopAttrib(void)
{
    struct cs_context *c = cs_ctx();
    int d = c->st.attrib_depth;
    GLbitfield mask = d > 0 && c->st.attrib ? c->st.attrib[d - 1].mask : 0;
    cs_stash_host_error(c);
    if (mask & GL_CURRENT_BIT) {
        /* And a current value the layer set after its last draw (cs_geom_restore_current) can
         * still be pending in Mesa and land after the pop, over the restored one (regress/
         * clip-popattrib-current-colour, seed 6973): a query first makes the host take it. */
        GLfloat flush[4];
        c->host->glGetFloatv(GL_CURRENT_COLOR, flush);
    }
    c->host->glPopAttrib();
    if (cs_host_error_after(c) == 0) {
        if (mask & GL_CURRENT_BIT)
            reissue_current(c);
        rebind_deleted_cubes(c);
        rebind_deleted_others(c);
        /* The saved objects' parameters first: the shadow frame still holds them.  Setting
         * them binds the faces on the host's GL_TEXTURE_2D and then the shadow's binding of
         * before the pop: the host's popped one goes back afterwards (without this a 2D
         * texture bound since the push stayed bound on the host). */
        GLint popped_2d = 0;
        c->host->glGetIntegerv(GL_TEXTURE_BINDING_2D, &popped_2d);
        emu_cube_params_pop(c);
        c->host->glBindTexture(GL_TEXTURE_2D, (GLuint)popped_2d);
        if (cs_state_pop_attrib(&c->st))
            c->st.serial++;
    }
    emu_share_reap(c);
}

/* ---------------------------------------------------------------------------------------- */
/* GLSL: a program object reads cube maps through samplerCube uniforms, which the layer cannot
 * serve from six 2D textures.  Say so once, when such a program is made current. */

static bool samples_cube(GLenum type)
{
    switch (type) {
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_CUBE_SHADOW:
    case GL_INT_SAMPLER_CUBE:
    case GL_UNSIGNED_INT_SAMPLER_CUBE:
        return true;
    default:
        return false;
    }
}

static bool program_samples_cube(struct cs_context *c, GLuint program)
{
    const struct cs_host *h = c->host;
    GLint n = 0;
    bool found = false;
    h->glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &n);
    for (GLint i = 0; i < n && !found; i++) {
        GLint size = 0;
        GLenum type = 0;
        char name[1];
        h->glGetActiveUniform(program, (GLuint)i, sizeof name, NULL, &size, &type, name);
        found = samples_cube(type);
    }
    return found;
}

void cs_emu_glsl_error(void)
{
    cs_error_once("glsl-cube", "GLSL sampling of an emulated cube map is not supported; the "
                  "draw samples no cube map (run with CUBESHIM_BACKEND=native where the host has "
                  "cube maps)");
}

static void GLAPIENTRY emu_glUseProgram(GLuint program)
{
    struct cs_context *c = cs_ctx();
    struct cs_emu_context *e = emu(c);
    c->host->glUseProgram(program);
    if (!program || program == e->glsl_checked || !c->host->glGetActiveUniform)
        return;
    cs_stash_host_error(c);                  /* UseProgram's own error stays the program's */
    if (program_samples_cube(c, program))
        cs_emu_glsl_error();
    while (c->host->glGetError())
        ;
    e->glsl_checked = program;
}

/* ---------------------------------------------------------------------------------------- */

void cs_emu_api_install(struct cs_context *c, struct cs_dispatch *d)
{
    const struct cs_host *h = c->host;
#define HOOK(name) do { if (h->name) d->name = emu_##name; } while (0)
    HOOK(glGetError);
    if (h->glGetString)
        d->glGetString = cs_track_glGetString;
    if (c->info.major >= 3 && h->glGetStringi)
        d->glGetStringi = cs_track_glGetStringi;
    HOOK(glGetIntegerv);
    HOOK(glGetInteger64v);
    HOOK(glGetBooleanv);
    HOOK(glGetFloatv);
    HOOK(glGetDoublev);
    HOOK(glEnable);
    HOOK(glDisable);
    HOOK(glIsEnabled);
    if (c->info.multitexture)
        HOOK(glActiveTexture);
    HOOK(glGenTextures);
    HOOK(glBindTexture);
    HOOK(glDeleteTextures);
    HOOK(glIsTexture);
    HOOK(glAreTexturesResident);
    HOOK(glPrioritizeTextures);
    HOOK(glTexGeni);
    HOOK(glTexGenf);
    HOOK(glTexGend);
    HOOK(glTexGeniv);
    HOOK(glTexGenfv);
    HOOK(glTexGendv);
    HOOK(glGetTexGeniv);
    HOOK(glGetTexGenfv);
    HOOK(glGetTexGendv);
    HOOK(glPushAttrib);
    HOOK(glPopAttrib);
    HOOK(glUseProgram);
#undef HOOK
    emu_api_image_install(c, d);
    emu_api_param_install(c, d);
    emu_api_lists_install(c, d);
}
