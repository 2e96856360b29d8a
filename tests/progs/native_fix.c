/* SPDX-License-Identifier: MIT */
/** \file native_fix.c — an enabled cube map that is not cube complete disables texturing.
 *
 * EXT_texture_cube_map, 3.8.1: "If cube map texturing is enabled at the time a primitive is
 * rasterized and if the set of six targets are not "cube complete", then it is as if texture
 * mapping were disabled.  The targets of a cube map texture are "cube complete" if the array 0
 * of all six targets have identical and square dimensions, the array 0 of all six targets were
 * specified with the same symbolic constant, and the array 0 of all six targets have the same
 * border width."  3.8.5: "If cube map texturing is enabled and TEXTURE_MIN_FILTER is one that
 * requires mipmap levels [...] and if the set of six targets are not "mipmap cube complete",
 * then it is as if texture mapping were disabled."  3.8.10: "If the cube map texture and any
 * of the three-, two-, or one-dimensional textures is enabled, then cube map texturing is used."
 *
 * So with an incomplete cube map AND a complete 2D (or 1D, 3D) texture enabled on one unit, the
 * fragment keeps its untextured colour; it must not fall back to the lower-priority target.
 * Each case draws one REPLACE-textured quad whose vertex colour is green and reports which
 * colour came out.  The "list-" cases draw through a display list that first (re)specifies
 * face 3: completeness is decided "at the time a primitive is rasterized", i.e. by what the
 * list did before its draw, not by the state when the list is called.  Options: --case NAME (default all), --list, --recreate (first leave a
 * complete cube map bound and enabled in a context and destroy it while current; the cases
 * then run in a new context — often at the same address — which must not inherit that state).
 */
#include <GL/osmesa.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cstest.h"
#include "glfn.h"
#include "scene.h"

static struct cst_gl gl;

enum cube_setup { CUBE_NONE, CUBE_COMPLETE, CUBE_MISSING_FACE, CUBE_SIZES, CUBE_FORMATS,
                  CUBE_NO_MIPMAPS };
enum { EN_1D = 1, EN_2D = 2, EN_3D = 4, EN_CUBE = 8 };

struct fix_case {
    const char *name;
    enum cube_setup cube;
    unsigned enables;
    const char *want;   /* colour name the spec gives */
    enum { DIRECT, LIST_ADDS_FACE, LIST_SHRINKS_FACE } draw;
};

static const struct fix_case cases[] = {
    {"missing-face+2d", CUBE_MISSING_FACE, EN_CUBE | EN_2D, "untextured", DIRECT},
    {"face-sizes+2d", CUBE_SIZES, EN_CUBE | EN_2D, "untextured", DIRECT},
    {"face-formats+2d", CUBE_FORMATS, EN_CUBE | EN_2D, "untextured", DIRECT},
    {"no-mipmaps+2d", CUBE_NO_MIPMAPS, EN_CUBE | EN_2D, "untextured", DIRECT},
    {"default-cube+2d", CUBE_NONE, EN_CUBE | EN_2D, "untextured", DIRECT},   /* object 0: no images */
    {"missing-face+1d", CUBE_MISSING_FACE, EN_CUBE | EN_1D, "untextured", DIRECT},
    {"missing-face+3d", CUBE_MISSING_FACE, EN_CUBE | EN_3D, "untextured", DIRECT},
    {"missing-face+1d+2d+3d", CUBE_MISSING_FACE, EN_CUBE | EN_1D | EN_2D | EN_3D, "untextured", DIRECT},
    {"list-adds-face+2d", CUBE_MISSING_FACE, EN_CUBE | EN_2D, "cube", LIST_ADDS_FACE},
    {"list-shrinks-face+2d", CUBE_COMPLETE, EN_CUBE | EN_2D, "untextured", LIST_SHRINKS_FACE},
    /* Controls: what the rules above do not touch. */
    {"missing-face-alone", CUBE_MISSING_FACE, EN_CUBE, "untextured", DIRECT},
    {"complete+2d", CUBE_COMPLETE, EN_CUBE | EN_2D, "cube", DIRECT},
    {"2d-alone", CUBE_NONE, EN_2D, "2d", DIRECT},
};

static const struct { const char *name; uint8_t rgba[4]; } colours[] = {
    {"untextured", {0, 255, 0, 255}}, {"cube", {0, 0, 255, 255}}, {"1d", {255, 255, 0, 255}},
    {"2d", {255, 0, 0, 255}}, {"3d", {255, 0, 255, 255}},
};

static const uint8_t *colour(const char *name)
{
    for (unsigned i = 0; i < sizeof colours / sizeof colours[0]; i++)
        if (!strcmp(colours[i].name, name))
            return colours[i].rgba;
    abort();
}

static const char *colour_name(const uint8_t px[4])
{
    for (unsigned i = 0; i < sizeof colours / sizeof colours[0]; i++)
        if (!memcmp(colours[i].rgba, px, 4))
            return colours[i].name;
    return "other";
}

static void nearest(GLenum target, bool mipmapped)
{
    gl.glTexParameteri(target, GL_TEXTURE_MIN_FILTER, mipmapped ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST);
    gl.glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* Complete, single-colour 1D, 2D and 3D textures bound to unit 0. */
static void bind_flat_textures(GLuint tex[3])
{
    uint8_t px[4 * 4 * 4];
    gl.glGenTextures(3, tex);
    gl.glBindTexture(GL_TEXTURE_1D, tex[0]);
    for (int i = 0; i < 4; i++)
        memcpy(&px[i * 4], colour("1d"), 4);
    gl.glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    nearest(GL_TEXTURE_1D, false);
    gl.glBindTexture(GL_TEXTURE_2D, tex[1]);
    for (int i = 0; i < 16; i++)
        memcpy(&px[i * 4], colour("2d"), 4);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    nearest(GL_TEXTURE_2D, false);
    gl.glBindTexture(GL_TEXTURE_3D, tex[2]);
    for (int i = 0; i < 16; i++)
        memcpy(&px[i * 4], colour("3d"), 4);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    nearest(GL_TEXTURE_3D, false);
}

static void bind_cube(GLuint *tex, enum cube_setup setup)
{
    uint8_t px[8 * 8 * 4];
    for (int i = 0; i < 64; i++)
        memcpy(&px[i * 4], colour("cube"), 4);
    gl.glGenTextures(1, tex);
    gl.glBindTexture(GL_TEXTURE_CUBE_MAP_EXT, *tex);
    for (int f = 0; f < 6; f++) {
        int size = (setup == CUBE_SIZES && f == 5) ? 4 : 8;
        GLenum ifmt = (setup == CUBE_FORMATS && f == 2) ? GL_RGB8 : GL_RGBA8;
        if (setup == CUBE_MISSING_FACE && f == 3)
            continue;
        gl.glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X_EXT + f, 0, ifmt, size, size, 0, GL_RGBA,
                        GL_UNSIGNED_BYTE, px);
    }
    nearest(GL_TEXTURE_CUBE_MAP_EXT, setup == CUBE_NO_MIPMAPS);
}

/* The probe quad, drawn directly or by a list that first gives face 3 an 8x8 (completing a cube
 * that lacked it) or a 4x4 image (making the cube's sizes differ). */
static void draw(const struct fix_case *c, const float dir[3])
{
    if (c->draw == DIRECT) {
        cst_draw_probe_quad(&gl, 0, 0, CST_W, dir);
        return;
    }
    uint8_t px[8 * 8 * 4];
    for (int i = 0; i < 64; i++)
        memcpy(&px[i * 4], colour("cube"), 4);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    int size = c->draw == LIST_ADDS_FACE ? 8 : 4;
    gl.glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X_EXT + 3, 0, GL_RGBA8, size, size, 0, GL_RGBA,
                    GL_UNSIGNED_BYTE, px);
    cst_draw_probe_quad(&gl, 0, 0, CST_W, dir);
    glEndList();
    glCallList(list);
    glDeleteLists(list, 1);
}

static const char *run_case(const struct fix_case *c)
{
    GLuint flat[3], cube = 0;
    bind_flat_textures(flat);
    if (c->cube != CUBE_NONE)
        bind_cube(&cube, c->cube);
    static const GLenum caps[4] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP_EXT};
    for (int i = 0; i < 4; i++)
        if (c->enables & (1u << i))
            gl.glEnable(caps[i]);
    gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl.glClear(GL_COLOR_BUFFER_BIT);
    gl.glColor4ub(0, 255, 0, 255);
    const float dir[3] = {1.0f, 0.2f, 0.3f};   /* +X face; inside the 1D/2D/3D images too */
    draw(c, dir);
    uint8_t px[4];
    cst_read_pixel(&gl, CST_W / 2, CST_H / 2, px);
    for (int i = 0; i < 4; i++)
        gl.glDisable(caps[i]);
    gl.glDeleteTextures(3, flat);
    if (cube)
        gl.glDeleteTextures(1, &cube);
    cst_check_gl_error(&gl, GL_NO_ERROR);
    const char *got = colour_name(px);
    CST_CHECK(!strcmp(got, c->want), "%s: the fragment is %s (%u,%u,%u,%u); the spec gives %s",
              c->name, got, px[0], px[1], px[2], px[3], c->want);
    return got;
}

int main(int argc, char **argv)
{
    const char *only = NULL;
    bool recreate = false;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--recreate"))
            recreate = true;
        else if (!strcmp(argv[i], "--case") && i + 1 < argc)
            only = argv[++i];
        else if (!strcmp(argv[i], "--list")) {
            for (unsigned k = 0; k < sizeof cases / sizeof cases[0]; k++)
                puts(cases[k].name);
            return 0;
        } else if (!strcmp(argv[i], "--expect-layer") && i + 1 < argc)
            i++;   /* accepted for the drivers; this program checks the spec either way */
        else if (strcmp(argv[i], "--raw"))
            cst_die("unknown option %s", argv[i]);
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char buf[CST_W * CST_H * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, CST_W, CST_H))
        cst_die("no OSMesa context");
    cst_gl_load_linked(&gl);
    if (recreate) {
        GLuint cube;
        bind_cube(&cube, CUBE_COMPLETE);
        gl.glEnable(GL_TEXTURE_CUBE_MAP_EXT);
        OSMesaDestroyContext(ctx);
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
        if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, CST_W, CST_H))
            cst_die("no second OSMesa context");
    }
    gl.glViewport(0, 0, CST_W, CST_H);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glOrtho(0, CST_W, 0, CST_H, -1, 1);
    bool found = false;
    for (unsigned k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        if (only && strcmp(only, cases[k].name))
            continue;
        found = true;
        cst_result(cases[k].name, "%s", run_case(&cases[k]));
    }
    if (!found)
        cst_die("no case named %s (see --list)", only);
    OSMesaDestroyContext(ctx);
    return cst_finish("native-fix");
}
