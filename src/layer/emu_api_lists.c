/* SPDX-License-Identifier: MIT */
/** \file emu_api_lists.c — the API half's commands inside display lists: recorded, run when the list is called.
 *
 * GL 1.3, 5.4: a command called while a list is compiled is recorded and executed when the list
 * is called (its errors too), except those 5.4 names as executed immediately (Gen/Delete/Is,
 * queries, proxies, client state).  Under emulation the host cannot record what the layer
 * answers itself -- a cube enable, a cube binding, a face's image -- so while the program
 * compiles, each such hook records an operation through the lists half (emu_lists.c,
 * cs_emu_list_record) that calls the hook's own immediate implementation at call time.  Images
 * are recorded with a copy of the bytes the command reads and the unpack state it reads them
 * with (the layer keeps no other copy of texels).  Outside glNewList the hooks cost one test.
 *
 * Which commands Mesa 22.3 executes at once even while compiling was measured: TexStorage2D,
 * GenerateMipmap and the FBO commands are (they are not recorded here); ActiveTexture and
 * PrioritizeTextures are compiled.
 */
#include "emu_internal.h"

#include <stdlib.h>
#include <string.h>

#define NOW(c) (&cs_emu(c)->now)
#define OP(exec, op) { exec, NULL, sizeof(op) }

static void run_or_record(struct cs_context *c, const struct cs_emu_op *op)
{
    if (cs_emu_list_record(c, op))
        op->exec(c, op);
}

static bool compiling(struct cs_context *c) { return cs_emu_list_compiling(c) != 0; }

static bool cube_target(GLenum target)
{
    int face;
    return emu_cube_enum_of(target, &face) != EMU_NOT_CUBE;
}

/* ---------------------------------------------------------------------------------------- */
/* Enables, units, bindings, texgen modes, the attribute stack, priorities */

struct enable_op { struct cs_emu_op base; GLenum cap; bool on; };

static void exec_enable(struct cs_context *c, const struct cs_emu_op *op)
{
    const struct enable_op *o = (const struct enable_op *)op;
    (o->on ? NOW(c)->glEnable : NOW(c)->glDisable)(o->cap);
}

/* The caps whose enable the shadow keeps (the others the host records itself). */
static bool layer_cap(GLenum cap)
{
    int face;
    return (cs_target_of(cap, &face) >= 0 && face < 0) ||
           (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q) ||
           cap == GL_TEXTURE_CUBE_MAP_SEAMLESS;
}

static void enable(GLenum cap, bool on)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || !layer_cap(cap)) {
        (on ? NOW(c)->glEnable : NOW(c)->glDisable)(cap);
        return;
    }
    struct enable_op op = { OP(exec_enable, op), cap, on };
    run_or_record(c, &op.base);
}

static void GLAPIENTRY rec_glEnable(GLenum cap) { enable(cap, true); }
static void GLAPIENTRY rec_glDisable(GLenum cap) { enable(cap, false); }

struct enum2_op { struct cs_emu_op base; GLenum a; GLuint b; };

static void exec_active(struct cs_context *c, const struct cs_emu_op *op)
{
    NOW(c)->glActiveTexture(((const struct enum2_op *)op)->a);
}

static void GLAPIENTRY rec_glActiveTexture(GLenum texture)
{
    struct cs_context *c = cs_ctx();
    struct enum2_op op = { OP(exec_active, op), texture, 0 };
    if (!compiling(c))
        NOW(c)->glActiveTexture(texture);
    else
        run_or_record(c, &op.base);
}

static void exec_bind(struct cs_context *c, const struct cs_emu_op *op)
{
    const struct enum2_op *o = (const struct enum2_op *)op;
    NOW(c)->glBindTexture(o->a, o->b);
}

static void GLAPIENTRY rec_glBindTexture(GLenum target, GLuint name)
{
    struct cs_context *c = cs_ctx();
    struct enum2_op op = { OP(exec_bind, op), target, name };
    if (!compiling(c))
        NOW(c)->glBindTexture(target, name);
    else
        run_or_record(c, &op.base);
}

struct texgen_op { struct cs_emu_op base; GLenum coord; GLint mode; bool vector; };

static void exec_texgen(struct cs_context *c, const struct cs_emu_op *op)
{
    const struct texgen_op *o = (const struct texgen_op *)op;
    if (o->vector)
        NOW(c)->glTexGeniv(o->coord, GL_TEXTURE_GEN_MODE, &o->mode);
    else
        NOW(c)->glTexGeni(o->coord, GL_TEXTURE_GEN_MODE, o->mode);
}

/* Only TEXTURE_GEN_MODE is the layer's; planes are the host's to record. */
#define REC_TEXGEN(sfx, type, vec, first)                                                    \
    static void GLAPIENTRY rec_glTexGen##sfx(GLenum coord, GLenum pname, type param)         \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        if (!compiling(c) || pname != GL_TEXTURE_GEN_MODE || (vec && !param)) {              \
            NOW(c)->glTexGen##sfx(coord, pname, param);                                      \
            return;                                                                          \
        }                                                                                    \
        struct texgen_op op = { OP(exec_texgen, op), coord, (GLint)(first), vec };           \
        run_or_record(c, &op.base);                                                          \
    }
REC_TEXGEN(i, GLint, false, param)
REC_TEXGEN(f, GLfloat, false, param)
REC_TEXGEN(d, GLdouble, false, param)
REC_TEXGEN(iv, const GLint *, true, param[0])
REC_TEXGEN(fv, const GLfloat *, true, param[0])
REC_TEXGEN(dv, const GLdouble *, true, param[0])

static void exec_push(struct cs_context *c, const struct cs_emu_op *op)
{
    NOW(c)->glPushAttrib(((const struct enum2_op *)op)->a);
}

static void exec_pop(struct cs_context *c, const struct cs_emu_op *op) { NOW(c)->glPopAttrib(); }

static void GLAPIENTRY rec_glPushAttrib(GLbitfield mask)
{
    struct cs_context *c = cs_ctx();
    struct enum2_op op = { OP(exec_push, op), mask, 0 };
    if (!compiling(c))
        NOW(c)->glPushAttrib(mask);
    else
        run_or_record(c, &op.base);
}

static void GLAPIENTRY rec_glPopAttrib(void)
{
    struct cs_context *c = cs_ctx();
    struct cs_emu_op op = OP(exec_pop, op);
    if (!compiling(c))
        NOW(c)->glPopAttrib();
    else
        run_or_record(c, &op);
}

struct prio_op { struct cs_emu_op base; GLsizei n; GLuint names_and_prios[]; };

static void exec_prio(struct cs_context *c, const struct cs_emu_op *op)
{
    const struct prio_op *o = (const struct prio_op *)op;
    GLclampf *prio = malloc((size_t)o->n * sizeof *prio + 1);
    if (!prio)
        return;
    memcpy(prio, o->names_and_prios + o->n, (size_t)o->n * sizeof *prio);
    NOW(c)->glPrioritizeTextures(o->n, o->names_and_prios, prio);
    free(prio);
}

static void GLAPIENTRY rec_glPrioritizeTextures(GLsizei n, const GLuint *names,
                                                const GLclampf *priorities)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || n <= 0 || !names || !priorities) {
        NOW(c)->glPrioritizeTextures(n, names, priorities);
        return;
    }
    size_t size = sizeof(struct prio_op) + 2 * (size_t)n * sizeof(GLuint);
    struct prio_op *op = malloc(size);
    if (!op) {
        emu_error(c, GL_OUT_OF_MEMORY, "glPrioritizeTextures");
        return;
    }
    op->base = (struct cs_emu_op){ exec_prio, NULL, size };
    op->n = n;
    memcpy(op->names_and_prios, names, (size_t)n * sizeof *names);
    memcpy(op->names_and_prios + n, priorities, (size_t)n * sizeof *priorities);
    run_or_record(c, &op->base);
    free(op);
}

/* ---------------------------------------------------------------------------------------- */
/* Texture parameters of the cube map */

struct param_op {
    struct cs_emu_op base;
    char kind;                    /* i f I (int vector) F (float vector) J (Iiv) U (Iuiv) */
    GLenum target, pname;
    union { GLint i[4]; GLfloat f[4]; GLuint u[4]; } v;
};

static void exec_param(struct cs_context *c, const struct cs_emu_op *op)
{
    const struct param_op *o = (const struct param_op *)op;
    const struct cs_dispatch *d = NOW(c);
    switch (o->kind) {
    case 'i': d->glTexParameteri(o->target, o->pname, o->v.i[0]); break;
    case 'f': d->glTexParameterf(o->target, o->pname, o->v.f[0]); break;
    case 'I': d->glTexParameteriv(o->target, o->pname, o->v.i); break;
    case 'F': d->glTexParameterfv(o->target, o->pname, o->v.f); break;
    case 'J': d->glTexParameterIiv(o->target, o->pname, o->v.i); break;
    case 'U': d->glTexParameterIuiv(o->target, o->pname, o->v.u); break;
    }
}

/* How many values a vector parameter has (the rest of the GL's are one). */
static int param_count(GLenum pname)
{
    return pname == GL_TEXTURE_BORDER_COLOR || pname == GL_TEXTURE_SWIZZLE_RGBA ? 4 : 1;
}

#define REC_PARAM(sfx, ptype, k, copy)                                                       \
    static void GLAPIENTRY rec_glTexParameter##sfx(GLenum target, GLenum pname, ptype param) \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        if (!compiling(c) || !cube_target(target)) {                                         \
            NOW(c)->glTexParameter##sfx(target, pname, param);                               \
            return;                                                                          \
        }                                                                                    \
        struct param_op op = { OP(exec_param, op), k, target, pname, { { 0 } } };            \
        copy;                                                                                \
        run_or_record(c, &op.base);                                                          \
    }
#define COPY_VEC(field)                                                                      \
    for (int i = 0; param && i < param_count(pname); i++)                                    \
        op.v.field[i] = param[i]
REC_PARAM(i, GLint, 'i', op.v.i[0] = param)
REC_PARAM(f, GLfloat, 'f', op.v.f[0] = param)
REC_PARAM(iv, const GLint *, 'I', COPY_VEC(i))
REC_PARAM(fv, const GLfloat *, 'F', COPY_VEC(f))
REC_PARAM(Iiv, const GLint *, 'J', COPY_VEC(i))
REC_PARAM(Iuiv, const GLuint *, 'U', COPY_VEC(u))

/* ---------------------------------------------------------------------------------------- */
/* Images: the bytes the command reads, and how it reads them */

static const GLenum unpack_pnames[6] = {
    GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT,
};
enum { U_SWAP, U_LSB, U_ROW_LENGTH, U_SKIP_ROWS, U_SKIP_PIXELS, U_ALIGNMENT };

/* Bytes per group (pixel) of format/type, 0 when unknown; *elem: bytes per element (a packed
 * type's group is one element); *bits: BITMAP counts bits. */
static size_t group_bytes(GLenum format, GLenum type, size_t *elem, bool *bits)
{
    size_t n = 0, s = 0;
    *bits = false;
    switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: case GL_RED_INTEGER:
    case GL_GREEN_INTEGER: case GL_BLUE_INTEGER: case GL_ALPHA_INTEGER: n = 1; break;
    case GL_LUMINANCE_ALPHA: case GL_RG: case GL_RG_INTEGER: case GL_DEPTH_STENCIL: n = 2; break;
    case GL_RGB: case GL_BGR: case GL_RGB_INTEGER: case GL_BGR_INTEGER: n = 3; break;
    case GL_RGBA: case GL_BGRA: case GL_RGBA_INTEGER: case GL_BGRA_INTEGER: n = 4; break;
    default: return 0;
    }
    switch (type) {
    case GL_BITMAP: *bits = true; *elem = 1; return 1;
    case GL_UNSIGNED_BYTE: case GL_BYTE: s = 1; break;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: s = 2; break;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: s = 4; break;
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return *elem = 1;
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return *elem = 2;
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
    case GL_UNSIGNED_INT_24_8: case GL_UNSIGNED_INT_10F_11F_11F_REV:
    case GL_UNSIGNED_INT_5_9_9_9_REV: return *elem = 4;
    case GL_FLOAT_32_UNSIGNED_INT_24_8_REV: return *elem = 8;
    default: return 0;
    }
    *elem = s;
    return n * s;
}

/* GL 1.3, 3.6.4 (Unpacking): the extent, from the pointer on, of a w x h image of format/type
 * under the unpack state u: skips, row length and alignment included. */
static size_t image_span(GLsizei w, GLsizei h, GLenum format, GLenum type, const GLint *u)
{
    bool bits;
    size_t s = 0, g = group_bytes(format, type, &s, &bits);
    if (!g || w <= 0 || h <= 0)
        return 0;
    size_t l = u[U_ROW_LENGTH] > 0 ? (size_t)u[U_ROW_LENGTH] : (size_t)w;
    size_t a = u[U_ALIGNMENT] > 0 ? (size_t)u[U_ALIGNMENT] : 4;
    size_t row = bits ? a * ((l + 8 * a - 1) / (8 * a)) : g * l;
    if (!bits && s < a)                 /* "if s < a", rows are padded to the alignment */
        row = a * ((row + a - 1) / a);
    size_t skip_px = (size_t)(u[U_SKIP_PIXELS] > 0 ? u[U_SKIP_PIXELS] : 0);
    size_t skip_rows = (size_t)(u[U_SKIP_ROWS] > 0 ? u[U_SKIP_ROWS] : 0);
    size_t last = bits ? (skip_px + (size_t)w + 7) / 8 : (skip_px + (size_t)w) * g;
    return (skip_rows + (size_t)h - 1) * row + last;
}

enum img_kind { IK_IMAGE, IK_SUB, IK_COPY, IK_COPY_SUB, IK_COMPRESSED, IK_COMPRESSED_SUB };

struct img_op {
    struct cs_emu_op base;
    enum img_kind kind;
    GLenum target, format, type;
    GLint level, ifmt, x, y, xoff, yoff, border;
    GLsizei w, h, size;
    bool has_data;
    GLint unpack[6];
    unsigned char data[];         /* has_data: what the command reads, from its pointer on */
};

static void run_img(struct cs_context *c, const struct img_op *o, const void *p)
{
    const struct cs_dispatch *d = NOW(c);
    switch (o->kind) {
    case IK_IMAGE:
        d->glTexImage2D(o->target, o->level, o->ifmt, o->w, o->h, o->border, o->format, o->type, p);
        break;
    case IK_SUB:
        d->glTexSubImage2D(o->target, o->level, o->xoff, o->yoff, o->w, o->h, o->format, o->type, p);
        break;
    case IK_COPY:
        d->glCopyTexImage2D(o->target, o->level, (GLenum)o->ifmt, o->x, o->y, o->w, o->h, o->border);
        break;
    case IK_COPY_SUB:
        d->glCopyTexSubImage2D(o->target, o->level, o->xoff, o->yoff, o->x, o->y, o->w, o->h);
        break;
    case IK_COMPRESSED:
        d->glCompressedTexImage2D(o->target, o->level, (GLenum)o->ifmt, o->w, o->h, o->border,
                                  o->size, p);
        break;
    case IK_COMPRESSED_SUB:
        d->glCompressedTexSubImage2D(o->target, o->level, o->xoff, o->yoff, o->w, o->h, o->format,
                                     o->size, p);
        break;
    }
}

/* At call time: the recorded bytes, read with the recorded unpack state, from client memory. */
static void exec_img(struct cs_context *c, const struct cs_emu_op *op)
{
    const struct img_op *o = (const struct img_op *)op;
    const struct cs_host *h = c->host;
    if (!o->has_data) {
        run_img(c, o, NULL);
        return;
    }
    GLint saved[6], pbo = 0;
    for (int i = 0; i < 6; i++) {
        h->glGetIntegerv(unpack_pnames[i], &saved[i]);
        h->glPixelStorei(unpack_pnames[i], o->unpack[i]);
    }
    if (h->glBindBuffer) {
        h->glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &pbo);
        if (pbo)
            h->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    }
    run_img(c, o, o->data);
    if (pbo)
        h->glBindBuffer(GL_PIXEL_UNPACK_BUFFER, (GLuint)pbo);
    for (int i = 0; i < 6; i++)
        h->glPixelStorei(unpack_pnames[i], saved[i]);
}

/* Record an image command: `len` bytes at `pixels` (client memory, or an offset into the
 * bound pixel unpack buffer, read now: GL 2.1, 5.4). */
static void record_img(struct cs_context *c, const struct img_op *proto, const void *pixels,
                       size_t len, const GLint *unpack)
{
    const struct cs_host *h = c->host;
    GLint pbo = 0;
    if (pixels || len)
        if (h->glBindBuffer)
            h->glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &pbo);
    bool data = len && (pixels || pbo);
    struct img_op *op = malloc(sizeof *op + (data ? len : 0));
    if (!op) {
        emu_error(c, GL_OUT_OF_MEMORY, "display list image");
        return;
    }
    *op = *proto;
    op->base = (struct cs_emu_op){ exec_img, NULL, sizeof *op + (data ? len : 0) };
    op->has_data = data;
    if (unpack)
        memcpy(op->unpack, unpack, sizeof op->unpack);
    if (data && pbo)
        h->glGetBufferSubData(GL_PIXEL_UNPACK_BUFFER, (GLintptr)pixels, (GLsizeiptr)len, op->data);
    else if (data)
        memcpy(op->data, pixels, len);
    run_or_record(c, &op->base);
    free(op);
}

static void read_unpack(struct cs_context *c, GLint u[6])
{
    for (int i = 0; i < 6; i++)
        c->host->glGetIntegerv(unpack_pnames[i], &u[i]);
    /* Compressed data is read as is: the copy is tight. */
}

/* The targets whose image commands the layer answers: faces and the other cube enums (whose
 * errors come when the list is called).  The cube proxy executes at once. */
static bool recorded_target(GLenum target)
{
    int face;
    enum emu_cube_enum k = emu_cube_enum_of(target, &face);
    return k != EMU_NOT_CUBE && k != EMU_CUBE_PROXY;
}

/* GL 1.5, 5.4: only TexImage* with a proxy target "are not compiled into the display list
 * but are executed immediately".  CopyTexImage2D and CopyTexSubImage2D take no proxy: a cube
 * proxy there is compiled like any other cube enum, its INVALID_ENUM comes when the list is
 * called (as on the host). */
static bool recorded_copy_target(GLenum target)
{
    int face;
    return emu_cube_enum_of(target, &face) != EMU_NOT_CUBE;
}

static void GLAPIENTRY rec_glTexImage2D(GLenum target, GLint level, GLint ifmt, GLsizei w,
                                        GLsizei h, GLint border, GLenum format, GLenum type,
                                        const void *pixels)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || !recorded_target(target)) {
        NOW(c)->glTexImage2D(target, level, ifmt, w, h, border, format, type, pixels);
        return;
    }
    GLint u[6];
    read_unpack(c, u);
    struct img_op proto = { .kind = IK_IMAGE, .target = target, .level = level, .ifmt = ifmt,
                            .w = w, .h = h, .border = border, .format = format, .type = type };
    record_img(c, &proto, pixels, image_span(w, h, format, type, u), u);
}

static void GLAPIENTRY rec_glTexSubImage2D(GLenum target, GLint level, GLint xoff, GLint yoff,
                                           GLsizei w, GLsizei h, GLenum format, GLenum type,
                                           const void *pixels)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || !recorded_target(target)) {
        NOW(c)->glTexSubImage2D(target, level, xoff, yoff, w, h, format, type, pixels);
        return;
    }
    GLint u[6];
    read_unpack(c, u);
    struct img_op proto = { .kind = IK_SUB, .target = target, .level = level, .xoff = xoff,
                            .yoff = yoff, .w = w, .h = h, .format = format, .type = type };
    record_img(c, &proto, pixels, image_span(w, h, format, type, u), u);
}

static void GLAPIENTRY rec_glCopyTexImage2D(GLenum target, GLint level, GLenum ifmt, GLint x,
                                            GLint y, GLsizei w, GLsizei h, GLint border)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || !recorded_copy_target(target)) {
        NOW(c)->glCopyTexImage2D(target, level, ifmt, x, y, w, h, border);
        return;
    }
    struct img_op proto = { .kind = IK_COPY, .target = target, .level = level, .ifmt = (GLint)ifmt,
                            .x = x, .y = y, .w = w, .h = h, .border = border };
    record_img(c, &proto, NULL, 0, NULL);
}

static void GLAPIENTRY rec_glCopyTexSubImage2D(GLenum target, GLint level, GLint xoff, GLint yoff,
                                               GLint x, GLint y, GLsizei w, GLsizei h)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || !recorded_copy_target(target)) {
        NOW(c)->glCopyTexSubImage2D(target, level, xoff, yoff, x, y, w, h);
        return;
    }
    struct img_op proto = { .kind = IK_COPY_SUB, .target = target, .level = level, .xoff = xoff,
                            .yoff = yoff, .x = x, .y = y, .w = w, .h = h };
    record_img(c, &proto, NULL, 0, NULL);
}

static void GLAPIENTRY rec_glCompressedTexImage2D(GLenum target, GLint level, GLenum ifmt,
                                                  GLsizei w, GLsizei h, GLint border,
                                                  GLsizei size, const void *data)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || !recorded_target(target)) {
        NOW(c)->glCompressedTexImage2D(target, level, ifmt, w, h, border, size, data);
        return;
    }
    GLint u[6];
    read_unpack(c, u);
    struct img_op proto = { .kind = IK_COMPRESSED, .target = target, .level = level,
                            .ifmt = (GLint)ifmt, .w = w, .h = h, .border = border, .size = size };
    record_img(c, &proto, data, size > 0 ? (size_t)size : 0, u);
}

static void GLAPIENTRY rec_glCompressedTexSubImage2D(GLenum target, GLint level, GLint xoff,
                                                     GLint yoff, GLsizei w, GLsizei h,
                                                     GLenum format, GLsizei size, const void *data)
{
    struct cs_context *c = cs_ctx();
    if (!compiling(c) || !recorded_target(target)) {
        NOW(c)->glCompressedTexSubImage2D(target, level, xoff, yoff, w, h, format, size, data);
        return;
    }
    GLint u[6];
    read_unpack(c, u);
    struct img_op proto = { .kind = IK_COMPRESSED_SUB, .target = target, .level = level,
                            .xoff = xoff, .yoff = yoff, .w = w, .h = h, .format = format,
                            .size = size };
    record_img(c, &proto, data, size > 0 ? (size_t)size : 0, u);
}

/* The 1D and 3D commands take no cube target here: a cube enum there is INVALID_ENUM, raised
 * when the list is called. */
struct error_op { struct cs_emu_op base; GLenum err; const char *caller; };

static void exec_error(struct cs_context *c, const struct cs_emu_op *op)
{
    const struct error_op *o = (const struct error_op *)op;
    emu_error(c, o->err, o->caller);
}

#define REC_GUARD(name)                                                                      \
    static void GLAPIENTRY rec_##name CS_PARAMS_##name                                       \
    {                                                                                        \
        struct cs_context *c = cs_ctx();                                                     \
        if (!compiling(c) || !cube_target(target)) {                                         \
            NOW(c)->name CS_ARGS_##name;                                                     \
            return;                                                                          \
        }                                                                                    \
        struct error_op op = { OP(exec_error, op), GL_INVALID_ENUM, #name "(target)" };      \
        run_or_record(c, &op.base);                                                          \
    }
REC_GUARD(glTexImage1D)
REC_GUARD(glTexImage3D)
REC_GUARD(glTexSubImage1D)
REC_GUARD(glTexSubImage3D)
REC_GUARD(glCopyTexImage1D)
REC_GUARD(glCopyTexSubImage1D)
REC_GUARD(glCopyTexSubImage3D)
REC_GUARD(glCompressedTexImage1D)
REC_GUARD(glCompressedTexImage3D)

/* ---------------------------------------------------------------------------------------- */

void emu_api_lists_install(struct cs_context *c, struct cs_dispatch *d)
{
    struct cs_emu_context *e = cs_emu(c);
    e->now = *d;
#define HOOK(name) do { if (e->now.name && c->host->name) d->name = rec_##name; } while (0)
    HOOK(glEnable);
    HOOK(glDisable);
    HOOK(glActiveTexture);
    HOOK(glBindTexture);
    HOOK(glTexGeni);
    HOOK(glTexGenf);
    HOOK(glTexGend);
    HOOK(glTexGeniv);
    HOOK(glTexGenfv);
    HOOK(glTexGendv);
    HOOK(glPushAttrib);
    HOOK(glPopAttrib);
    HOOK(glPrioritizeTextures);
    HOOK(glTexParameteri);
    HOOK(glTexParameterf);
    HOOK(glTexParameteriv);
    HOOK(glTexParameterfv);
    HOOK(glTexParameterIiv);
    HOOK(glTexParameterIuiv);
    HOOK(glTexImage2D);
    HOOK(glTexSubImage2D);
    HOOK(glCopyTexImage2D);
    HOOK(glCopyTexSubImage2D);
    HOOK(glCompressedTexImage2D);
    HOOK(glCompressedTexSubImage2D);
    HOOK(glTexImage1D);
    HOOK(glTexImage3D);
    HOOK(glTexSubImage1D);
    HOOK(glTexSubImage3D);
    HOOK(glCopyTexImage1D);
    HOOK(glCopyTexSubImage1D);
    HOOK(glCopyTexSubImage3D);
    HOOK(glCompressedTexImage1D);
    HOOK(glCompressedTexImage3D);
#undef HOOK
}
