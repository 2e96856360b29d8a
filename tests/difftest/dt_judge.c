/* SPDX-License-Identifier: MIT */
/** \file dt_judge.c — notes for the harness's classification: a draw with an incomplete cube map
 * enabled beside another texture target, where Mesa is known to deviate.
 *
 * conformance/expectations.txt: "Mesa samples the enabled 2D texture when the enabled cube map
 * is incomplete, instead of acting as if texturing were disabled".  OpenGL 1.2.1, 3.8.10: "If
 * ... the texture image bound to the enabled texture target is not complete, then it is as if
 * texture mapping were disabled"; EXT_texture_cube_map: the cube map target has the highest
 * priority, and a cube map is complete when its six base images are square, of one size, one
 * internal format and one border ("cube complete") and, for a mipmapping minification filter,
 * each face is mipmap complete.  The judge reads the state through the GL it runs on (the
 * harness uses the native backend's run, which answers per the spec) and computes completeness
 * itself; it prints `N <op> D1 unit=<u>` before a draw where that situation holds.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "dt.h"

#include <GL/gl.h>
#include <GL/glext.h>

struct level { GLint w, h, fmt, border; };

static struct level level_of(GLenum face, GLint lv)
{
    struct level l = { 0, 0, 0, 0 };
    glGetTexLevelParameteriv(face, lv, GL_TEXTURE_WIDTH, &l.w);
    glGetTexLevelParameteriv(face, lv, GL_TEXTURE_HEIGHT, &l.h);
    glGetTexLevelParameteriv(face, lv, GL_TEXTURE_INTERNAL_FORMAT, &l.fmt);
    glGetTexLevelParameteriv(face, lv, GL_TEXTURE_BORDER, &l.border);
    return l;
}

static int mipmapping(GLint min_filter)
{
    return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}

/* The bound cube map of the active unit, per the rules quoted above. */
int dt_cube_complete(void)
{
    GLint base = 0, max = 1000, minf = GL_NEAREST_MIPMAP_LINEAR;
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, &base);
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, &max);
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &minf);
    struct level b = level_of(GL_TEXTURE_CUBE_MAP_POSITIVE_X, base);
    if (b.w <= 0 || b.w != b.h || base > max)
        return 0;
    for (GLenum f = 0; f < 6; f++) {
        struct level l = level_of(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, base);
        if (l.w != b.w || l.h != b.h || l.fmt != b.fmt || l.border != b.border)
            return 0;
    }
    if (!mipmapping(minf))
        return 1;
    GLint inner = b.w - 2 * b.border, p = base;
    while ((inner >> (p - base)) > 1)
        p++;
    GLint q = p < max ? p : max;
    for (GLint lv = base + 1; lv <= q; lv++) {
        GLint want = inner >> (lv - base);
        want = (want < 1 ? 1 : want) + 2 * b.border;
        for (GLenum f = 0; f < 6; f++) {
            struct level l = level_of(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, lv);
            if (l.w != want || l.h != want || l.fmt != b.fmt || l.border != b.border)
                return 0;
        }
    }
    return 1;
}

void dt_note_draw(const struct dt_exec_opts *o, int opno, FILE *out)
{
    if (!o->notes)
        return;
    GLint active = GL_TEXTURE0, units = 1;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    for (GLint u = 0; u < units && u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + (GLenum)u);
        if (!glIsEnabled(GL_TEXTURE_CUBE_MAP))
            continue;
        if (!(glIsEnabled(GL_TEXTURE_1D) || glIsEnabled(GL_TEXTURE_2D) ||
              glIsEnabled(GL_TEXTURE_3D)))
            continue;
        if (!dt_cube_complete())
            fprintf(out, "N %d D1 unit=%d\n", opno, u);
    }
    glActiveTexture((GLenum)active);
    while (glGetError() != GL_NO_ERROR) {
    }
}
