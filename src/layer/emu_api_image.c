/* SPDX-License-Identifier: MIT */
/** \file emu_api_image.c — cube-map face images, image and level queries, and the cube proxy under emulation.
 *
 * Each face of a cube map is a host 2D texture: an operation on a face target runs on that
 * texture, bound for the moment to the host's GL_TEXTURE_2D of the active unit (emu_with_faces),
 * after src/core has validated what the spec says about cube faces (the square rule, levels,
 * borders, sizes).  Formats are the host's to judge, as they are for its own 2D textures.  The
 * cube proxy is the layer's, answered with the help of the host's PROXY_TEXTURE_2D.  The layer
 * keeps no copy of any texel.
 */
#include "emu_internal.h"

#include <string.h>

static struct cs_emu_context *emu(struct cs_context *c) { return cs_emu(c); }

/* ---------------------------------------------------------------------------------------- */
/* The host's PROXY_TEXTURE_2D, borrowed to answer for PROXY_TEXTURE_CUBE_MAP */

static int floor_log2(GLsizei v)
{
    int k = 0;
    while (v >>= 1)
        k++;
    return k;
}

void emu_proxy2d_issue(struct cs_context *c, const struct emu_proxy_cmd *cmd, int level)
{
    const struct cs_host *h = c->host;
    const GLenum p2 = GL_PROXY_TEXTURE_2D;
    switch (cmd ? cmd->kind : EMU_PROXY_NONE) {
    case EMU_PROXY_IMAGE:
        h->glTexImage2D(p2, cmd->level, cmd->internal_format, cmd->width, cmd->height,
                        cmd->border, cmd->format, cmd->type, NULL);
        return;
    case EMU_PROXY_COMPRESSED:
        h->glCompressedTexImage2D(p2, cmd->level, (GLenum)cmd->internal_format, cmd->width,
                                  cmd->height, cmd->border, cmd->image_size, NULL);
        return;
    case EMU_PROXY_STORAGE:
        h->glTexStorage2D(p2, cmd->level, (GLenum)cmd->internal_format, cmd->width, cmd->height);
        return;
    case EMU_PROXY_NONE: {
        /* Larger than any level allows: the host refuses it, without an error, and clears the
         * level (GL 1.3, 3.8.11: "If the image array would not be supported ... no error is
         * generated, and the proxy state is set to zero"). */
        int max = emu(c)->max_texture_size;
        GLsizei big = max >= (1 << 28) ? (1 << 30) : 4 * max;
        h->glTexImage2D(p2, level, GL_RGBA, big, big, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        return;
    }
    }
}

void emu_proxy2d_restore(struct cs_context *c, int level)
{
    struct emu_proxy *p = &emu(c)->proxy;
    const struct emu_proxy_cmd *s = &p->prog2d_storage;
    if (level >= 0 && level < EMU_PROXY_LEVELS &&
        (s->kind == EMU_PROXY_NONE || p->prog2d[level].seq > s->seq)) {
        emu_proxy2d_issue(c, &p->prog2d[level], level);
        return;
    }
    int top = floor_log2(emu(c)->max_texture_size);
    if (top >= EMU_PROXY_LEVELS)
        top = EMU_PROXY_LEVELS - 1;
    for (int l = 0; l <= top; l++)
        emu_proxy2d_issue(c, NULL, l);
    if (s->kind != EMU_PROXY_NONE)
        emu_proxy2d_issue(c, s, 0);
    for (int l = 0; l <= top; l++)
        if (p->prog2d[l].kind != EMU_PROXY_NONE && p->prog2d[l].seq > s->seq)
            emu_proxy2d_issue(c, &p->prog2d[l], l);
}

void emu_proxy2d_record(struct cs_context *c, const struct emu_proxy_cmd *cmd)
{
    struct emu_proxy *p = &emu(c)->proxy;
    struct emu_proxy_cmd rec = *cmd;
    rec.seq = ++p->seq;
    if (cmd->kind == EMU_PROXY_STORAGE)
        p->prog2d_storage = rec;
    else if (cmd->level >= 0 && cmd->level < EMU_PROXY_LEVELS)
        p->prog2d[cmd->level] = rec;
}

/* GL 1.4, 3.8.8: "If GENERATE_MIPMAP is TRUE ... whenever the level base array is changed" the
 * other levels are derived from it; the host does that for the face, the shadow follows. */
static void shadow_mipmaps(struct cs_texture *t, int face)
{
    int base = t->base_level;
    if (!t->generate_mipmap || base < 0 || base >= CS_MAX_LEVELS || face >= t->nfaces)
        return;
    const struct cs_image b = t->img[face][base];
    int w = b.width, h = b.height;
    for (int l = base + 1; b.defined && l < CS_MAX_LEVELS && l <= t->max_level; l++) {
        if (w == 1 && h == 1)
            break;
        w = w > 1 ? w / 2 : 1;
        h = h > 1 ? h / 2 : 1;
        cs_texture_set_image(t, face, l, w, h, 1, 0, b.internal_format);
    }
}

static void shadow_image(struct cs_context *c, struct cs_texture *t, int face, GLint level,
                         GLsizei w, GLsizei h, GLint border, GLint ifmt)
{
    cs_texture_set_image(t, face, level, w, h, 1, border, (GLenum)ifmt);
    if (level == t->base_level)
        shadow_mipmaps(t, face);
    emu_cube_changed(c, t);
}

/* ---------------------------------------------------------------------------------------- */
/* TexImage2D */

struct ti2 {
    GLenum target;
    GLint level, ifmt;
    GLsizei w, h;
    GLint border;
    GLenum format, type;
    const void *pixels;
    bool ok;
};

/* src/core validates the target, level, size, border and the square rule.  An error it finds
 * that disappears with a plain RGBA8 format is about the formats: those the host judges (it
 * takes float and integer formats the 1999 rules never listed). */
static GLenum teximage_error(struct cs_context *c, const struct ti2 *a, int *supported)
{
    struct cs_tex_limits lim;
    emu_tex_limits(emu(c), &lim);
    GLenum err = cs_teximage2d_error(a->target, a->level, a->ifmt, a->w, a->h, a->border,
                                     a->format, a->type, &lim, supported);
    if (err && !cs_teximage2d_error(a->target, a->level, GL_RGBA8, a->w, a->h, a->border,
                                    GL_RGBA, GL_UNSIGNED_BYTE, &lim, supported))
        err = 0;
    return err;
}

static bool face_teximage(struct cs_context *c, int face, void *arg)
{
    struct ti2 *a = arg;
    cs_stash_host_error(c);
    c->host->glTexImage2D(GL_TEXTURE_2D, a->level, a->ifmt, a->w, a->h, a->border, a->format,
                          a->type, a->pixels);
    a->ok = cs_host_error_after(c) == 0;
    return false;
}

static void face_image(struct cs_context *c, int face, struct ti2 *a)
{
    int supported;
    /* EXT_texture_cube_map, 3.8.1: "When the target parameter to TexImage2D is one of the six
     * cube map 2D image targets, the error INVALID_VALUE is generated if the width and height
     * parameters are not equal." */
    GLenum err = teximage_error(c, a, &supported);
    if (err) {
        emu_error(c, err, "glTexImage2D(cube face)");
        return;
    }
    struct cs_emu_texture *x;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_bound_cube(c, &x);
    if (!t) {
        emu_oom(c, "glTexImage2D");
    } else {
        emu_with_faces(c, x, 1u << face, face_teximage, a);
        if (a->ok)
            shadow_image(c, t, face, a->level, a->w, a->h, a->border, a->ifmt);
    }
    pthread_mutex_unlock(&c->share->lock);
}

/* EXT_texture_cube_map, 3.8.7: "determining that a given cube map texture is supported with
 * PROXY_TEXTURE_CUBE_MAP_EXT indicates that all six of the cube map 2D images are supported.
 * Likewise, if the specified PROXY_TEXTURE_CUBE_MAP_EXT is not supported, none of the six cube
 * map 2D images are supported."  One answer for all six: src/core's rules and the host's
 * acceptance of one face as a 2D texture. */
void emu_proxy_cube(struct cs_context *c, const struct emu_proxy_cmd *cmd, bool core_ok)
{
    struct cs_emu_context *e = emu(c);
    GLint w = 0;
    cs_emu_lists_suspend(c);               /* a host may compile proxy commands (Mesa: the cube's) */
    cs_stash_host_error(c);
    emu_proxy2d_issue(c, cmd, cmd->level);
    GLenum err = cs_host_error_after(c);
    if (!err)
        c->host->glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D,
                                          cmd->kind == EMU_PROXY_STORAGE ? 0 : cmd->level,
                                          GL_TEXTURE_WIDTH, &w);
    bool accepted = core_ok && (cmd->width == 0 || w == cmd->width);
    emu_proxy2d_restore(c, cmd->kind == EMU_PROXY_STORAGE ? -1 : cmd->level);
    cs_emu_lists_resume(c);
    if (err)
        return;
    struct emu_proxy_cmd rec = *cmd;
    rec.seq = ++e->proxy.seq;
    if (cmd->kind != EMU_PROXY_STORAGE) {
        e->proxy.cube[cmd->level] = accepted ? rec : (struct emu_proxy_cmd){ 0 };
        return;
    }
    for (int l = 0; l < EMU_PROXY_LEVELS; l++)
        e->proxy.cube[l] = accepted && l < cmd->level ? rec : (struct emu_proxy_cmd){ 0 };
}

static void proxy_image(struct cs_context *c, const struct ti2 *a)
{
    int supported = 0;
    GLenum err = teximage_error(c, a, &supported);
    if (err) {
        emu_error(c, err, "glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP)");
        return;
    }
    struct emu_proxy_cmd cmd = {
        .kind = EMU_PROXY_IMAGE, .level = a->level, .internal_format = a->ifmt,
        .width = a->w, .height = a->h, .border = a->border, .format = a->format, .type = a->type,
    };
    emu_proxy_cube(c, &cmd, supported);
}

static void GLAPIENTRY emu_glTexImage2D(GLenum target, GLint level, GLint ifmt, GLsizei w,
                                        GLsizei h, GLint border, GLenum format, GLenum type,
                                        const void *pixels)
{
    struct cs_context *c = cs_ctx();
    int face;
    struct ti2 a = { target, level, ifmt, w, h, border, format, type, pixels, false };
    switch (emu_cube_enum_of(target, &face)) {
    case EMU_CUBE_FACE: face_image(c, face, &a); return;
    case EMU_CUBE_PROXY: proxy_image(c, &a); return;
    case EMU_CUBE_MAP:
    case EMU_CUBE_ARRAY: emu_error(c, GL_INVALID_ENUM, "glTexImage2D(target)"); return;
    case EMU_NOT_CUBE: break;
    }
    if (target != GL_PROXY_TEXTURE_2D) {
        c->host->glTexImage2D(target, level, ifmt, w, h, border, format, type, pixels);
        return;
    }
    cs_stash_host_error(c);
    c->host->glTexImage2D(target, level, ifmt, w, h, border, format, type, pixels);
    if (!cs_host_error_after(c))
        emu_proxy2d_record(c, &(struct emu_proxy_cmd){
            .kind = EMU_PROXY_IMAGE, .level = level, .internal_format = ifmt, .width = w,
            .height = h, .border = border, .format = format, .type = type });
}

/* ---------------------------------------------------------------------------------------- */
/* CopyTexImage2D, sub-images, image queries */

struct cti2 { GLint level; GLenum ifmt; GLint x, y; GLsizei w, h; GLint border; bool ok; };

static bool face_copyteximage(struct cs_context *c, int face, void *arg)
{
    struct cti2 *a = arg;
    cs_stash_host_error(c);
    c->host->glCopyTexImage2D(GL_TEXTURE_2D, a->level, a->ifmt, a->x, a->y, a->w, a->h,
                              a->border);
    a->ok = cs_host_error_after(c) == 0;
    return false;
}

/* EXT_texture_cube_map, 3.8.2: "When the target parameter to CopyTexImage2D is one of the six
 * cube map 2D image targets, the error INVALID_VALUE is generated if the width and height
 * parameters are not equal." */
static void GLAPIENTRY emu_glCopyTexImage2D(GLenum target, GLint level, GLenum ifmt, GLint x,
                                            GLint y, GLsizei w, GLsizei h, GLint border)
{
    struct cs_context *c = cs_ctx();
    int face;
    enum emu_cube_enum k = emu_cube_enum_of(target, &face);
    if (k == EMU_NOT_CUBE) {
        c->host->glCopyTexImage2D(target, level, ifmt, x, y, w, h, border);
        return;
    }
    struct cs_tex_limits lim;
    emu_tex_limits(emu(c), &lim);
    GLenum err = cs_copyteximage2d_error(target, level, (int)ifmt, w, h, border, &lim);
    if (err && !(ifmt >= 1 && ifmt <= 4) &&
        !cs_copyteximage2d_error(target, level, GL_RGBA8, w, h, border, &lim))
        err = 0;                                    /* a format for the host to judge */
    if (err) {
        emu_error(c, err, "glCopyTexImage2D");
        return;
    }
    struct cti2 a = { level, ifmt, x, y, w, h, border, false };
    struct cs_emu_texture *ex;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_bound_cube(c, &ex);
    if (!t) {
        emu_oom(c, "glCopyTexImage2D");
    } else {
        emu_with_faces(c, ex, 1u << face, face_copyteximage, &a);
        if (a.ok)
            shadow_image(c, t, face, level, w, h, border, (GLint)ifmt);
    }
    pthread_mutex_unlock(&c->share->lock);
}

/* The operations on one face that change no image's size: the host validates them against
 * the face's 2D texture, whose state is the face's. */
enum face_op { OP_SUB, OP_COPY_SUB, OP_COMPRESSED_SUB, OP_GET_IMAGE, OP_GET_COMPRESSED,
               OP_LEVEL_IV, OP_LEVEL_FV };

struct face_call {
    enum face_op op;
    GLint level, xoff, yoff, x, y;
    GLsizei w, h, size;
    GLenum format, type, pname;
    const void *src;
    void *dst;
    bool ok;
};

static bool face_run(struct cs_context *c, int face, void *arg)
{
    struct face_call *a = arg;
    const struct cs_host *h = c->host;
    const GLenum t2 = GL_TEXTURE_2D;
    union { GLint i[4]; GLfloat f[4]; } level_v = { { 0 } };
    cs_stash_host_error(c);
    switch (a->op) {
    case OP_SUB:
        h->glTexSubImage2D(t2, a->level, a->xoff, a->yoff, a->w, a->h, a->format, a->type, a->src);
        break;
    case OP_COPY_SUB:
        h->glCopyTexSubImage2D(t2, a->level, a->xoff, a->yoff, a->x, a->y, a->w, a->h);
        break;
    case OP_COMPRESSED_SUB:
        h->glCompressedTexSubImage2D(t2, a->level, a->xoff, a->yoff, a->w, a->h, a->format,
                                     a->size, a->src);
        break;
    case OP_GET_IMAGE: h->glGetTexImage(t2, a->level, a->format, a->type, a->dst); break;
    case OP_GET_COMPRESSED: h->glGetCompressedTexImage(t2, a->level, a->dst); break;
    case OP_LEVEL_IV: h->glGetTexLevelParameteriv(t2, a->level, a->pname, level_v.i); break;
    case OP_LEVEL_FV: h->glGetTexLevelParameterfv(t2, a->level, a->pname, level_v.f); break;
    }
    a->ok = cs_host_error_after(c) == 0;
    /* "When an error is generated, the command has no effect" (GL 1.3, 2.5), not even on
     * params: Mesa writes an uninitialised value when GetTexLevelParameter fails (seed 6482,
     * difftest D6), so the answer goes through a buffer of ours. */
    if (a->ok && a->dst && (a->op == OP_LEVEL_IV || a->op == OP_LEVEL_FV))
        memcpy(a->dst, &level_v, a->op == OP_LEVEL_IV ? sizeof(GLint) : sizeof(GLfloat));
    return false;
}

/* Run a on face `face` of the active unit's cube map; level beyond the cube's: INVALID_VALUE. */
static void on_face(struct cs_context *c, int face, struct face_call *a, const char *caller)
{
    if (!emu_cube_level_ok(c, a->level)) {
        emu_error(c, GL_INVALID_VALUE, caller);
        return;
    }
    struct cs_emu_texture *x;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_bound_cube(c, &x);
    if (!t) {
        emu_oom(c, caller);
    } else {
        emu_with_faces(c, x, 1u << face, face_run, a);
        bool changes = a->op == OP_SUB || a->op == OP_COPY_SUB || a->op == OP_COMPRESSED_SUB;
        if (a->ok && changes) {
            if (a->level == t->base_level)
                shadow_mipmaps(t, face);
            emu_cube_changed(c, t);
        }
    }
    pthread_mutex_unlock(&c->share->lock);
}

/* Face targets go to on_face; other cube enums are INVALID_ENUM; the rest is the host's. */
static bool face_target(struct cs_context *c, GLenum target, int *face, const char *caller)
{
    enum emu_cube_enum k = emu_cube_enum_of(target, face);
    if (k == EMU_CUBE_FACE)
        return true;
    if (k != EMU_NOT_CUBE)
        emu_error(c, GL_INVALID_ENUM, caller);
    *face = k == EMU_NOT_CUBE ? -1 : -2;
    return false;
}

static void GLAPIENTRY emu_glTexSubImage2D(GLenum target, GLint level, GLint xoff, GLint yoff,
                                           GLsizei w, GLsizei h, GLenum format, GLenum type,
                                           const void *pixels)
{
    struct cs_context *c = cs_ctx();
    int face;
    if (face_target(c, target, &face, "glTexSubImage2D(target)"))
        on_face(c, face, &(struct face_call){ .op = OP_SUB, .level = level, .xoff = xoff,
                .yoff = yoff, .w = w, .h = h, .format = format, .type = type, .src = pixels },
                "glTexSubImage2D(level)");
    else if (face == -1)
        c->host->glTexSubImage2D(target, level, xoff, yoff, w, h, format, type, pixels);
}

static void GLAPIENTRY emu_glCopyTexSubImage2D(GLenum target, GLint level, GLint xoff,
                                               GLint yoff, GLint x, GLint y, GLsizei w, GLsizei h)
{
    struct cs_context *c = cs_ctx();
    int face;
    if (face_target(c, target, &face, "glCopyTexSubImage2D(target)"))
        on_face(c, face, &(struct face_call){ .op = OP_COPY_SUB, .level = level, .xoff = xoff,
                .yoff = yoff, .x = x, .y = y, .w = w, .h = h }, "glCopyTexSubImage2D(level)");
    else if (face == -1)
        c->host->glCopyTexSubImage2D(target, level, xoff, yoff, x, y, w, h);
}

static void GLAPIENTRY emu_glCompressedTexSubImage2D(GLenum target, GLint level, GLint xoff,
                                                     GLint yoff, GLsizei w, GLsizei h,
                                                     GLenum format, GLsizei size, const void *data)
{
    struct cs_context *c = cs_ctx();
    int face;
    if (face_target(c, target, &face, "glCompressedTexSubImage2D(target)"))
        on_face(c, face, &(struct face_call){ .op = OP_COMPRESSED_SUB, .level = level,
                .xoff = xoff, .yoff = yoff, .w = w, .h = h, .format = format, .size = size,
                .src = data }, "glCompressedTexSubImage2D(level)");
    else if (face == -1)
        c->host->glCompressedTexSubImage2D(target, level, xoff, yoff, w, h, format, size, data);
}

/* EXT_texture_cube_map, 6.1.4: TEXTURE_CUBE_MAP_POSITIVE_X_EXT ... "indicate the respective
 * face of a cube map texture"; the whole cube map and the proxy are INVALID_ENUM (GL 1.3,
 * 3.8.11: proxies "must never be queried using GetTexImage"). */
static void GLAPIENTRY emu_glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type,
                                         void *pixels)
{
    struct cs_context *c = cs_ctx();
    int face;
    if (face_target(c, target, &face, "glGetTexImage(target)"))
        on_face(c, face, &(struct face_call){ .op = OP_GET_IMAGE, .level = level,
                .format = format, .type = type, .dst = pixels }, "glGetTexImage(level)");
    else if (face == -1)
        c->host->glGetTexImage(target, level, format, type, pixels);
}

static void GLAPIENTRY emu_glGetCompressedTexImage(GLenum target, GLint level, void *img)
{
    struct cs_context *c = cs_ctx();
    int face;
    if (face_target(c, target, &face, "glGetCompressedTexImage(target)"))
        on_face(c, face, &(struct face_call){ .op = OP_GET_COMPRESSED, .level = level,
                .dst = img }, "glGetCompressedTexImage(level)");
    else if (face == -1)
        c->host->glGetCompressedTexImage(target, level, img);
}

/* ---------------------------------------------------------------------------------------- */
/* GetTexLevelParameter: faces from their host texture, the proxy from the layer's record. */

/* OpenGL 1.2, 3.8.7 (on which the extension is written): "Each initial texture array is null
 * (zero width, height, and depth, zero border width, internal format 1, and zero-sized
 * components)."  The host answers GL_RGBA for a null 2D image, and strips borders when an image
 * is specified (a 6x6 face with border 1 reads back as 4x4, border 0); the shadow has what the
 * program specified.  The same corrections as the native backend's (track.c), so that both
 * answer alike.  `face` < 0: the cube proxy. */
static bool level_fixup(struct cs_context *c, int face, GLint level, GLenum pname, GLint host_w,
                        GLint *out)
{
    if (pname == GL_TEXTURE_INTERNAL_FORMAT) {
        *out = 1;
        return host_w == 0;
    }
    if (face < 0 || level < 0 || level >= CS_MAX_LEVELS ||
        (pname != GL_TEXTURE_WIDTH && pname != GL_TEXTURE_HEIGHT && pname != GL_TEXTURE_BORDER))
        return false;
    pthread_mutex_lock(&c->share->lock);
    const struct cs_texture *t = emu_cube_of_unit(c, c->st.active_unit);
    const struct cs_image *im = t && t->nfaces == 6 ? &t->img[face][level] : NULL;
    bool fixed = im && im->defined && im->border > 0;
    if (fixed)
        *out = pname == GL_TEXTURE_WIDTH ? im->width : pname == GL_TEXTURE_HEIGHT ? im->height
                                                                                  : im->border;
    pthread_mutex_unlock(&c->share->lock);
    return fixed;
}

static void fix_level_answer(struct cs_context *c, int face, GLint level, GLenum pname,
                             void *params, bool fv, bool host_ok)
{
    GLint w = 0, fixed;
    if (!host_ok || !params)
        return;
    if (pname == GL_TEXTURE_INTERNAL_FORMAT) {
        if (face >= 0) {
            struct face_call a = { .op = OP_LEVEL_IV, .level = level, .pname = GL_TEXTURE_WIDTH,
                                   .dst = &w };
            on_face(c, face, &a, "glGetTexLevelParameter");
        } else {
            c->host->glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, level, GL_TEXTURE_WIDTH, &w);
        }
    }
    if (!level_fixup(c, face, level, pname, w, &fixed))
        return;
    if (fv)
        *(GLfloat *)params = (GLfloat)fixed;
    else
        *(GLint *)params = fixed;
}

static void proxy_level_query(struct cs_context *c, GLint level, GLenum pname, void *params,
                              bool fv)
{
    if (!emu_cube_level_ok(c, level)) {
        emu_error(c, GL_INVALID_VALUE, "glGetTexLevelParameter(GL_PROXY_TEXTURE_CUBE_MAP)");
        return;
    }
    const struct emu_proxy_cmd *cmd = &emu(c)->proxy.cube[level];
    cs_emu_lists_suspend(c);
    emu_proxy2d_issue(c, cmd, level);
    union { GLint i[4]; GLfloat f[4]; } v = { { 0 } };
    if (fv)
        c->host->glGetTexLevelParameterfv(GL_PROXY_TEXTURE_2D, level, pname, v.f);
    else
        c->host->glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, level, pname, v.i);
    bool ok = cs_host_error_after(c) == 0;
    if (ok && params)                       /* no write on error (face_fn) */
        memcpy(params, &v, fv ? sizeof(GLfloat) : sizeof(GLint));
    fix_level_answer(c, -1, level, pname, params, fv, ok);
    emu_proxy2d_restore(c, cmd->kind == EMU_PROXY_STORAGE ? -1 : level);
    cs_emu_lists_resume(c);
}

/* EXT_texture_cube_map, 6.1.3: "Note that TEXTURE_CUBE_MAP_EXT is not a valid <target>
 * parameter for GetTexLevelParameter because it does not specify a particular cube map
 * face." */
static void level_param(GLenum target, GLint level, GLenum pname, void *params, bool fv)
{
    struct cs_context *c = cs_ctx();
    int face;
    struct face_call a = { .op = fv ? OP_LEVEL_FV : OP_LEVEL_IV, .level = level, .pname = pname,
                           .dst = params };
    switch (emu_cube_enum_of(target, &face)) {
    case EMU_CUBE_FACE:
        on_face(c, face, &a, "glGetTexLevelParameter(level)");
        fix_level_answer(c, face, level, pname, params, fv, a.ok);
        return;
    case EMU_CUBE_PROXY:
        cs_stash_host_error(c);
        proxy_level_query(c, level, pname, params, fv);
        return;
    case EMU_CUBE_MAP:
    case EMU_CUBE_ARRAY:
        emu_error(c, GL_INVALID_ENUM, "glGetTexLevelParameter(target)");
        return;
    case EMU_NOT_CUBE:
        break;
    }
    if (!fv) {
        c->host->glGetTexLevelParameteriv(target, level, pname, params);
        return;
    }
    /* GL 1.3, 2.5: "the command generating the error is ignored": Mesa 22.3's fv form writes
     * an uninitialised value for an invalid pname on any target (seeds 25041 37547 45110). */
    GLfloat *f = params, before = f ? *f : 0;
    cs_stash_host_error(c);
    c->host->glGetTexLevelParameterfv(target, level, pname, f);
    if (cs_host_error_after(c) && f)
        *f = before;
}

static void GLAPIENTRY emu_glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname,
                                                    GLint *params)
{
    level_param(target, level, pname, params, false);
}

static void GLAPIENTRY emu_glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname,
                                                    GLfloat *params)
{
    level_param(target, level, pname, params, true);
}

/* ---------------------------------------------------------------------------------------- */
/* Compressed images */

struct cci2 { GLint level; GLenum ifmt; GLsizei w, h; GLint border; GLsizei size; const void *data; bool ok; };

static bool face_compressed(struct cs_context *c, int face, void *arg)
{
    struct cci2 *a = arg;
    cs_stash_host_error(c);
    c->host->glCompressedTexImage2D(GL_TEXTURE_2D, a->level, a->ifmt, a->w, a->h, a->border,
                                    a->size, a->data);
    a->ok = cs_host_error_after(c) == 0;
    return false;
}

/* ARB_texture_compression: CompressedTexImage2D takes the targets TexImage2D takes, under the
 * same size rules; the format and the data size are the host's to judge. */
static void compressed_face(struct cs_context *c, int face, struct cci2 *a)
{
    if (!emu_cube_level_ok(c, a->level) || a->w != a->h || a->w < 0) {
        emu_error(c, GL_INVALID_VALUE, "glCompressedTexImage2D(cube face)");
        return;
    }
    struct cs_emu_texture *x;
    pthread_mutex_lock(&c->share->lock);
    struct cs_texture *t = emu_bound_cube(c, &x);
    if (!t) {
        emu_oom(c, "glCompressedTexImage2D");
    } else {
        emu_with_faces(c, x, 1u << face, face_compressed, a);
        if (a->ok)
            shadow_image(c, t, face, a->level, a->w, a->h, a->border, (GLint)a->ifmt);
    }
    pthread_mutex_unlock(&c->share->lock);
}

static void GLAPIENTRY emu_glCompressedTexImage2D(GLenum target, GLint level, GLenum ifmt,
                                                  GLsizei w, GLsizei h, GLint border,
                                                  GLsizei size, const void *data)
{
    struct cs_context *c = cs_ctx();
    int face;
    struct emu_proxy_cmd cmd = { .kind = EMU_PROXY_COMPRESSED, .level = level,
                                 .internal_format = (GLint)ifmt, .width = w, .height = h,
                                 .border = border, .image_size = size };
    switch (emu_cube_enum_of(target, &face)) {
    case EMU_CUBE_FACE:
        compressed_face(c, face, &(struct cci2){ level, ifmt, w, h, border, size, data, false });
        return;
    case EMU_CUBE_PROXY:
        if (!emu_cube_level_ok(c, level) || w < 0 || h < 0) {
            emu_error(c, GL_INVALID_VALUE, "glCompressedTexImage2D(proxy)");
            return;
        }
        emu_proxy_cube(c, &cmd, w == h && w <= emu(c)->max_cube_size);
        return;
    case EMU_CUBE_MAP:
    case EMU_CUBE_ARRAY:
        emu_error(c, GL_INVALID_ENUM, "glCompressedTexImage2D(target)");
        return;
    case EMU_NOT_CUBE:
        break;
    }
    if (target != GL_PROXY_TEXTURE_2D) {
        c->host->glCompressedTexImage2D(target, level, ifmt, w, h, border, size, data);
        return;
    }
    cs_stash_host_error(c);
    c->host->glCompressedTexImage2D(target, level, ifmt, w, h, border, size, data);
    if (!cs_host_error_after(c))
        emu_proxy2d_record(c, &cmd);
}

/* ---------------------------------------------------------------------------------------- */

void emu_api_image_install(struct cs_context *c, struct cs_dispatch *d)
{
    const struct cs_host *h = c->host;
#define HOOK(name) do { if (h->name) d->name = emu_##name; } while (0)
    HOOK(glTexImage2D);
    HOOK(glTexSubImage2D);
    HOOK(glCopyTexImage2D);
    HOOK(glCopyTexSubImage2D);
    HOOK(glCompressedTexImage2D);
    HOOK(glCompressedTexSubImage2D);
    HOOK(glGetCompressedTexImage);
    HOOK(glGetTexImage);
    HOOK(glGetTexLevelParameteriv);
    HOOK(glGetTexLevelParameterfv);
#undef HOOK
}
