/* SPDX-License-Identifier: MIT */
/** \file fault.c — a deliberately wrong GL, for the differential tester's negative controls.
 *
 * Preloaded (LD_PRELOAD) into cubeshim-difftest on the raw host, it changes one behaviour,
 * chosen by DT_FAULT, the way an emulation bug would; difftest.py must find the divergence,
 * classify it as the backend's, and shrink it to the call that shows it:
 *
 *   binding    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP) answers one more than the truth
 *              (when it answers: refused between Begin and End, it writes nothing)
 *   qreflect   glTexGen*(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP) is accepted silently
 *   magfilter  GL_TEXTURE_MAG_FILTER of a cube map is stored swapped (NEAREST <-> LINEAR)
 *   flipface   the -Y face's image is uploaded upside down (seen only in pixels)
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))

static int fault(const char *name)
{
    const char *f = getenv("DT_FAULT");
    return f && strcmp(f, name) == 0;
}

#define NEXT(ret, fn, params) \
    static ret(*next) params; \
    if (!next) \
        next = (ret(*) params)dlsym(RTLD_NEXT, #fn)

/* A driver that answers the binding off by one when it answers: a query the GL refuses
 * (between Begin and End) writes nothing, here as on the true GL.  Whether the GL wrote is
 * seen by a sentinel in the destination (the caller's contents are put back if not). */
#define NOT_WRITTEN ((GLint)0x7A5A5A7A)

EXPORT void glGetIntegerv(GLenum pname, GLint *v)
{
    NEXT(void, glGetIntegerv, (GLenum, GLint *));
    if (!(fault("binding") && pname == GL_TEXTURE_BINDING_CUBE_MAP && v)) {
        next(pname, v);
        return;
    }
    GLint before = *v;
    *v = NOT_WRITTEN;
    next(pname, v);
    if (*v == NOT_WRITTEN)
        *v = before;
    else if (*v)
        *v += 1;
}

EXPORT void glTexGeni(GLenum coord, GLenum pname, GLint param)
{
    NEXT(void, glTexGeni, (GLenum, GLenum, GLint));
    if (fault("qreflect") && coord == GL_Q && param == GL_REFLECTION_MAP)
        return;
    next(coord, pname, param);
}

EXPORT void glTexParameteri(GLenum target, GLenum pname, GLint param)
{
    NEXT(void, glTexParameteri, (GLenum, GLenum, GLint));
    if (fault("magfilter") && target == GL_TEXTURE_CUBE_MAP && pname == GL_TEXTURE_MAG_FILTER)
        param = param == GL_NEAREST ? GL_LINEAR : param == GL_LINEAR ? GL_NEAREST : param;
    next(target, pname, param);
}

EXPORT void glTexImage2D(GLenum target, GLint level, GLint ifmt, GLsizei w, GLsizei h,
                         GLint border, GLenum fmt, GLenum type, const void *pixels)
{
    NEXT(void, glTexImage2D, (GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,
                              const void *));
    if (fault("flipface") && target == GL_TEXTURE_CUBE_MAP_NEGATIVE_Y && pixels && w > 0 &&
        h > 1 && w <= 64 && h <= 64 && fmt == GL_RGBA && type == GL_UNSIGNED_BYTE) {
        static unsigned char flipped[68 * 68 * 4];
        size_t row = (size_t)w * 4;
        for (GLsizei y = 0; y < h; y++)
            memcpy(flipped + row * (size_t)y, (const unsigned char *)pixels + row * (size_t)(h - 1 - y), row);
        pixels = flipped;
    }
    next(target, level, ifmt, w, h, border, fmt, type, pixels);
}
