/* SPDX-License-Identifier: MIT */
/** \file emu.c — the emulating front end's life: attach, detach, texture records, share groups.
 *
 * An emulating backend's attach calls cs_emu_attach: it learns the host's limits, creates the
 * context's default cube map (six host 2D textures), points every dispatch slot that touches
 * cube-map state at the API half (emu_api*.c), lets the geometry half (emu_geom.c,
 * emu_lists.c) hook the drawing slots, and finally calls the backend's own attach.
 *
 * Texture names are the program's (the shadow table of the share group); the host only ever
 * sees names the layer got from the host's glGenTextures.  A texture deleted by name while some
 * context still holds it (bound there, or saved by glPushAttrib) keeps its host objects as a
 * "zombie" until nobody does, so that no context ever re-binds a host name that was freed.
 */
#include "emu_internal.h"

#include <stdlib.h>
#include <string.h>

/* ---------------------------------------------------------------------------------------- */
/* Accessors */

struct cs_emu_context *cs_emu(struct cs_context *c) { return c->backend_data; }

const struct cs_emu_backend *cs_emu_backend_of(struct cs_context *c)
{
    return cs_emu(c) ? cs_emu(c)->backend : NULL;
}

void **cs_emu_backend_data(struct cs_context *c) { return &cs_emu(c)->backend_data; }
void **cs_emu_geom_data(struct cs_context *c) { return &cs_emu(c)->geom_data; }

/* The geometry half (branch emu-geom) defines these; until it is linked in, these defaults let
 * the API half build and run on its own (a draw then simply goes to the host). */
__attribute__((weak)) void cs_emu_geom_install(struct cs_context *c, struct cs_dispatch *d) {}
__attribute__((weak)) void cs_emu_geom_fini(struct cs_context *c) {}
__attribute__((weak)) void cs_emu_lists_suspend(struct cs_context *c) {}
__attribute__((weak)) void cs_emu_lists_resume(struct cs_context *c) {}
__attribute__((weak)) bool cs_emu_list_record(struct cs_context *c, const struct cs_emu_op *op)
{
    return true;
}
__attribute__((weak)) GLenum cs_emu_list_compiling(struct cs_context *c) { return 0; }
__attribute__((weak)) bool cs_emu_list_get(struct cs_context *c, GLenum pname, GLint *value)
{
    return false;
}

bool cs_emu_usable(const struct cs_host_info *info, const char **why)
{
    if (info->gles || info->core_profile || info->ff_units < 1) {
        *why = "emulation needs a fixed-function pipeline (a compatibility-profile context)";
        return false;
    }
    return true;
}

/* ---------------------------------------------------------------------------------------- */
/* Targets and limits */

enum emu_cube_enum emu_cube_enum_of(GLenum target, int *face)
{
    *face = cs_cube_face_from_target(target);
    if (*face >= 0)
        return EMU_CUBE_FACE;
    switch (target) {
    case GL_TEXTURE_CUBE_MAP: return EMU_CUBE_MAP;
    case GL_PROXY_TEXTURE_CUBE_MAP: return EMU_CUBE_PROXY;
    case GL_TEXTURE_CUBE_MAP_ARRAY:
    case GL_PROXY_TEXTURE_CUBE_MAP_ARRAY: return EMU_CUBE_ARRAY;
    default: return EMU_NOT_CUBE;
    }
}

struct cs_texture *emu_bound_cube(struct cs_context *c, struct cs_emu_texture **x)
{
    struct cs_texture *t = emu_cube_of_unit(c, c->st.active_unit);
    *x = cs_emu_texture(c, t);
    return *x ? t : NULL;
}

bool emu_cube_level_ok(struct cs_context *c, GLint level)
{
    return cs_tex_max_interior_at_level(cs_emu(c)->max_cube_size, level) >= 0;
}

void emu_oom(struct cs_context *c, const char *caller)
{
    cs_set_error(c, GL_OUT_OF_MEMORY, caller);
}

void emu_error(struct cs_context *c, GLenum err, const char *caller)
{
    if (!c->error)
        cs_stash_host_error(c);
    cs_set_error(c, err, caller);
}

void emu_tex_limits(const struct cs_emu_context *e, struct cs_tex_limits *lim)
{
    lim->max_texture_size = e->max_texture_size;
    lim->max_cube_map_texture_size = e->max_cube_size;
    lim->npot = e->npot;
}

/* ---------------------------------------------------------------------------------------- */
/* Texture records */

struct cs_texture *emu_cube_of_unit(struct cs_context *c, unsigned u)
{
    struct cs_emu_context *e = cs_emu(c);
    struct cs_texture *t = NULL;
    if (u < CS_MAX_UNITS)
        t = c->st.unit[u].bound[CS_TARGET_CUBE];
    else if (e->cube_hi && u < e->max_units)
        t = e->cube_hi[u - CS_MAX_UNITS];
    return t ? t : c->st.defaults[CS_TARGET_CUBE];
}

/* Binding a fresh name creates it, as a 2D texture: each face exists on the host from now. */
static bool touch_face(struct cs_context *c, int face, void *arg) { return true; }

static void make_host_objects(struct cs_context *c, struct cs_texture *t, struct emu_tex *x)
{
    const struct cs_host *h = c->host;
    if (t->target == CS_TARGET_CUBE) {
        h->glGenTextures(6, x->pub.face_host);
        x->host_target = GL_TEXTURE_2D;
        emu_with_faces(c, &x->pub, 0x3f, touch_face, NULL);
        emu_cube_params_fresh(&x->pub);
    } else if (t->target >= 0) {
        if (t->name)
            h->glGenTextures(1, &x->pub.host_name);
        x->host_target = cs_target_enum((enum cs_target)t->target);
    }
}

struct cs_emu_texture *cs_emu_texture(struct cs_context *c, struct cs_texture *t)
{
    if (!t)
        return NULL;
    struct emu_tex *x = t->emu;
    if (!x) {
        x = calloc(1, sizeof *x);
        if (!x)
            return NULL;
        t->emu = x;
    }
    if (!x->host_target && t->target >= 0)
        make_host_objects(c, t, x);
    return &x->pub;
}

void emu_texture_release(struct cs_context *c, struct cs_texture *t, bool host_ok)
{
    struct emu_tex *x = t ? t->emu : NULL;
    if (!x)
        return;
    if (x->pub.derived && x->pub.free_derived)
        x->pub.free_derived(c, x->pub.derived);
    if (host_ok && x->host_target) {
        if (t->target == CS_TARGET_CUBE)
            c->host->glDeleteTextures(6, x->pub.face_host);
        else if (x->pub.host_name)
            c->host->glDeleteTextures(1, &x->pub.host_name);
    }
    free(x);
    t->emu = NULL;
}

GLuint emu_host_name(struct cs_context *c, struct cs_texture *t)
{
    if (!t || !t->name)
        return 0;
    struct cs_emu_texture *x = cs_emu_texture(c, t);
    return x ? x->host_name : 0;
}

GLuint emu_program_2d(struct cs_context *c)
{
    struct cs_unit *u = emu_active_unit(c);
    if (u)
        return emu_host_name(c, u->bound[CS_TARGET_2D]);
    GLint v = 0;
    c->host->glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
    return (GLuint)v;
}

void emu_with_faces(struct cs_context *c, const struct cs_emu_texture *x, unsigned faces,
                    emu_face_fn fn, void *arg)
{
    const struct cs_host *h = c->host;
    cs_emu_lists_suspend(c);
    GLuint program = emu_program_2d(c);
    for (int f = 0; f < 6; f++) {
        if (!(faces & (1u << f)))
            continue;
        h->glBindTexture(GL_TEXTURE_2D, x->face_host[f]);
        if (!fn(c, f, arg))
            break;
    }
    h->glBindTexture(GL_TEXTURE_2D, program);
    cs_emu_lists_resume(c);
}

struct cs_texture *emu_texture_object(struct cs_context *c, GLuint name)
{
    struct cs_texture *t = name ? cs_texture_lookup(&c->share->textures, name) : NULL;
    struct emu_tex *x = emu_tex_of(t);
    return t && (t->target >= 0 || (x && x->host_target)) ? t : NULL;
}

void emu_tex_desc(const struct cs_texture *t, struct cs_tex_image img[6][CS_MAX_LEVELS],
                  struct cs_tex_desc *desc)
{
    memset(desc, 0, sizeof *desc);
    desc->target = t->target < 0 ? CS_TEX_NONE : (enum cs_tex_target)t->target;
    desc->base_level = t->base_level;
    desc->max_level = t->max_level;
    desc->min_filter = t->min_filter;
    desc->num_levels = CS_MAX_LEVELS;
    for (int f = 0; f < 6; f++) {
        for (int l = 0; l < CS_MAX_LEVELS; l++) {
            const struct cs_image *s = f < t->nfaces ? &t->img[f][l] : NULL;
            img[f][l] = (struct cs_tex_image){
                .width = s ? s->width : 0, .height = s ? s->height : 0,
                .depth = s ? s->depth : 0, .border = s ? s->border : 0,
                .internal_format = s ? (int)s->internal_format : 0, .defined = s && s->defined,
            };
        }
        desc->images[f] = img[f];
    }
}

/* The shadow's targets are src/core's, in the same (priority) order. */
_Static_assert((int)CS_TARGET_CUBE == (int)CS_TEX_CUBE && (int)CS_TARGET_3D == (int)CS_TEX_3D &&
               (int)CS_TARGET_2D == (int)CS_TEX_2D && (int)CS_TARGET_1D == (int)CS_TEX_1D,
               "shadow and core target orders differ");

static GLuint match_host(struct cs_texture *t, GLuint host, int *face)
{
    struct emu_tex *x = t ? t->emu : NULL;
    if (!x || !x->host_target)
        return 0;
    if (t->target == CS_TARGET_CUBE) {
        for (int f = 0; f < 6; f++)
            if (x->pub.face_host[f] == host) {
                *face = f;
                return 1;
            }
        return 0;
    }
    return x->pub.host_name == host;
}

GLuint emu_program_name_of_host(struct cs_context *c, GLuint host, int *face)
{
    *face = -1;
    if (!host)
        return 0;
    GLuint name = 0;
    pthread_mutex_lock(&c->share->lock);
    const struct cs_map *m = &c->share->textures.map;
    for (size_t i = 0; i < m->cap && !name; i++)
        if (m->keys[i] && match_host(m->vals[i], host, face))
            name = m->keys[i];
    pthread_mutex_unlock(&c->share->lock);
    return name;
}

void emu_cube_changed(struct cs_context *c, struct cs_texture *t)
{
    struct cs_emu_texture *x = cs_emu_texture(c, t);
    if (x)
        x->images_serial++;
    c->share->generation++;
    const struct cs_emu_backend *b = cs_emu_backend_of(c);
    if (b && b->cube_changed)
        b->cube_changed(c, t);
}

/* ---------------------------------------------------------------------------------------- */
/* Share groups */

static pthread_mutex_t shares_lock = PTHREAD_MUTEX_INITIALIZER;
static struct emu_share *shares;

static struct emu_share *share_attach(struct cs_share *s)
{
    pthread_mutex_lock(&shares_lock);
    struct emu_share *es = shares;
    while (es && es->share != s)
        es = es->next;
    if (!es && (es = calloc(1, sizeof *es))) {
        es->share = s;
        es->next = shares;
        shares = es;
    }
    if (es)
        es->refs++;
    pthread_mutex_unlock(&shares_lock);
    return es;
}

/* The last emulating context of a group is going: free what the front end hung on its
 * textures (the host frees its objects with its last context). */
static void share_last_detach(struct cs_context *c, struct emu_share *es)
{
    struct cs_map *m = &c->share->textures.map;
    for (size_t i = 0; i < m->cap; i++)
        if (m->keys[i])
            emu_texture_release(c, m->vals[i], false);
    for (size_t i = 0; i < es->nzombies; i++) {
        emu_texture_release(c, es->zombies[i], false);
        cs_texture_unref(es->zombies[i]);
    }
    free(es->zombies);
}

static void share_detach(struct cs_context *c, struct emu_share *es)
{
    if (!es)
        return;
    pthread_mutex_lock(&shares_lock);
    bool last = --es->refs == 0;
    if (last)
        for (struct emu_share **p = &shares; *p; p = &(*p)->next)
            if (*p == es) {
                *p = es->next;
                break;
            }
    pthread_mutex_unlock(&shares_lock);
    if (last) {
        pthread_mutex_lock(&c->share->lock);
        share_last_detach(c, es);
        pthread_mutex_unlock(&c->share->lock);
        free(es);
    }
}

void emu_share_name_used(struct cs_emu_context *e, GLuint name)
{
    if (e->share && name > e->share->max_name)
        e->share->max_name = name;
}

void emu_share_add_zombie(struct cs_context *c, struct cs_texture *t)
{
    struct emu_share *es = cs_emu(c)->share;
    if (es && es->nzombies == es->zcap) {
        size_t cap = es->zcap ? es->zcap * 2 : 8;
        struct cs_texture **z = realloc(es->zombies, cap * sizeof *z);
        if (z) {
            es->zombies = z;
            es->zcap = cap;
        }
    }
    if (!es || es->nzombies == es->zcap) {
        emu_texture_release(c, t, true);   /* out of memory: free now, as GL would */
        cs_texture_unref(t);
        return;
    }
    es->zombies[es->nzombies++] = t;
}

void emu_share_reap(struct cs_context *c)
{
    struct emu_share *es = cs_emu(c)->share;
    if (!es || !es->nzombies)
        return;
    pthread_mutex_lock(&c->share->lock);
    size_t k = 0;
    for (size_t i = 0; i < es->nzombies; i++) {
        struct cs_texture *t = es->zombies[i];
        if (t->refcount == 1) {
            emu_texture_release(c, t, true);
            cs_texture_unref(t);
        } else {
            es->zombies[k++] = t;
        }
    }
    es->nzombies = k;
    pthread_mutex_unlock(&c->share->lock);
}

/* ---------------------------------------------------------------------------------------- */
/* Attach and detach */

static GLint host_int(struct cs_context *c, GLenum pname, GLint fallback)
{
    GLint v = fallback;
    c->host->glGetIntegerv(pname, &v);
    if (c->host->glGetError())
        v = fallback;
    return v;
}

/* MAX_CUBE_MAP_TEXTURE_SIZE: the largest power of two whose faces the host accepts as 2D
 * textures (asked with its PROXY_TEXTURE_2D), and at least the spec's minimum, 16. */
static int probe_max_cube(struct cs_context *c, int max_texture_size)
{
    const struct cs_host *h = c->host;
    int s = 1;
    while (s <= max_texture_size / 2)
        s *= 2;
    for (; s > 16; s /= 2) {
        GLint w = 0;
        h->glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        h->glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
        if (w == s)
            break;
    }
    emu_proxy2d_restore(c, 0);
    return s < 16 ? 16 : s;
}

static bool host_has_npot(struct cs_context *c)
{
    if (c->info.major >= 2)
        return true;
    const char *ext = (const char *)c->host->glGetString(GL_EXTENSIONS);
    return ext && strstr(ext, "GL_ARB_texture_non_power_of_two");
}

static void learn_limits(struct cs_context *c, struct cs_emu_context *e)
{
    cs_stash_host_error(c);
    e->ff_units = c->st.nunits;
    e->max_texture_size = c->info.max_texture_size > 0 ? c->info.max_texture_size : 64;
    e->npot = host_has_npot(c);
    e->glsl = c->info.major >= 2 && c->host->glUseProgram;
    unsigned units = e->ff_units;
    if (c->info.major >= 2) {
        GLint combined = host_int(c, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, 0);
        GLint coords = host_int(c, GL_MAX_TEXTURE_COORDS, 0);
        if ((unsigned)combined > units)
            units = (unsigned)combined;
        if ((unsigned)coords > units)
            units = (unsigned)coords;
    }
    e->max_units = units;
    e->max_cube_size = probe_max_cube(c, e->max_texture_size);
    if (units > CS_MAX_UNITS)
        e->cube_hi = calloc(units - CS_MAX_UNITS, sizeof *e->cube_hi);
    while (c->host->glGetError())
        ;
}

void cs_emu_attach(struct cs_context *c, const struct cs_emu_backend *b)
{
    struct cs_emu_context *e = c->backend_data;
    bool fresh = !e;
    if (fresh) {
        e = calloc(1, sizeof *e);
        if (!e) {
            cs_error_once("oom-emu", "out of memory for the emulation's context record; this "
                          "context passes GL through without cube maps");
            return;
        }
        c->backend_data = e;
        e->backend = b;
        e->share = share_attach(c->share);
        learn_limits(c, e);
        cs_emu_texture(c, c->st.defaults[CS_TARGET_CUBE]);   /* the default cube's six faces */
    }
    e->plan_valid = false;
    cs_emu_api_install(c, &c->dispatch);
    cs_emu_geom_install(c, &c->dispatch);
    if (fresh && b && b->attach)
        b->attach(c);
}

void cs_emu_detach(struct cs_context *c)
{
    struct cs_emu_context *e = c->backend_data;
    if (!e)
        return;
    if (e->backend && e->backend->detach)
        e->backend->detach(c);
    cs_emu_geom_fini(c);
    emu_cube_params_free(c);
    /* Not current any more: memory only; the host frees its objects with the context. */
    pthread_mutex_lock(&c->share->lock);
    emu_texture_release(c, c->st.defaults[CS_TARGET_CUBE], false);
    for (unsigned u = CS_MAX_UNITS; e->cube_hi && u < e->max_units; u++)
        cs_texture_unref(e->cube_hi[u - CS_MAX_UNITS]);
    pthread_mutex_unlock(&c->share->lock);
    free(e->cube_hi);
    share_detach(c, e->share);
    free(e);
    c->backend_data = NULL;
}
