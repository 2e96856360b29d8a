/* SPDX-License-Identifier: MIT */
/** \file test_teximage.c — TexImage2D / CopyTexImage2D errors for cube face targets and the cube proxy.
 *
 * EXT_texture_cube_map, 3.8.1: "When the target parameter to TexImage2D is one of the six cube
 * map 2D image targets, the error INVALID_VALUE is generated if the width and height parameters
 * are not equal."  3.8.7: "determining that a given cube map texture is supported with
 * PROXY_TEXTURE_CUBE_MAP_EXT indicates that all six of the cube map 2D images are supported.
 * Likewise, if the specified PROXY_TEXTURE_CUBE_MAP_EXT is not supported, none of the six cube
 * map 2D images are supported."  3.8.1: "2^(k-lod)+2bt for image arrays level 0 through k".
 */
#include "check.h"
#include "cs_core.h"
#include "rng.h"

#include <GL/gl.h>
#include <GL/glext.h>

#define PX GL_TEXTURE_CUBE_MAP_POSITIVE_X
#define PROXY GL_PROXY_TEXTURE_CUBE_MAP

static const struct cs_tex_limits lim = { 1024, 512, 0 };      /* k = 9 for cube maps */
static const struct cs_tex_limits lim_npot = { 1024, 512, 1 };

static unsigned tex(unsigned target, int level, int ifmt, int w, int h, int border)
{
    return cs_teximage2d_error(target, level, ifmt, w, h, border, GL_RGBA, GL_UNSIGNED_BYTE, &lim,
                               NULL);
}

static int proxy_ok(int level, int ifmt, int w, int h, int border, const struct cs_tex_limits *l,
                    unsigned *err)
{
    int ok = -1;
    *err = cs_teximage2d_error(PROXY, level, ifmt, w, h, border, GL_RGBA, GL_UNSIGNED_BYTE, l, &ok);
    return ok;
}

static void test_face_targets(void)
{
    for (unsigned f = 0; f < 6; f++) {
        check_gl_error(tex(PX + f, 0, GL_RGBA, 64, 64, 0), 0);
        check_gl_error(tex(PX + f, 0, GL_RGBA, 64, 32, 0), GL_INVALID_VALUE);   /* not square */
        check_gl_error(tex(PX + f, 0, GL_RGBA, 32, 64, 0), GL_INVALID_VALUE);
    }
    check_gl_error(tex(GL_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0), 0);   /* 2D may be oblong */
    check_gl_error(tex(PX, -1, GL_RGBA, 64, 64, 0), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 9, GL_RGBA, 1, 1, 0), 0);                /* 2^(9-9) = 1 */
    check_gl_error(tex(PX, 9, GL_RGBA, 2, 2, 0), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 10, GL_RGBA, 1, 1, 0), GL_INVALID_VALUE); /* level > k */
    check_gl_error(tex(PX, 0, GL_RGBA, 512, 512, 0), 0);
    check_gl_error(tex(PX, 0, GL_RGBA, 514, 514, 1), 0);            /* 2^9 + 2 bt */
    check_gl_error(tex(PX, 0, GL_RGBA, 1024, 1024, 0), GL_INVALID_VALUE);  /* > cube max */
    check_gl_error(tex(GL_TEXTURE_2D, 0, GL_RGBA, 1024, 1024, 0), 0);       /* 2D max is 1024 */
    check_gl_error(tex(PX, 1, GL_RGBA, 512, 512, 0), GL_INVALID_VALUE);     /* 2^(9-1) = 256 */
    check_gl_error(tex(PX, 0, GL_RGBA, 66, 66, 1), 0);
    check_gl_error(tex(PX, 0, GL_RGBA, 65, 65, 1), GL_INVALID_VALUE);       /* 63: not 2^n */
    check_gl_error(tex(PX, 0, GL_RGBA, 48, 48, 0), GL_INVALID_VALUE);
    check_gl_error(cs_teximage2d_error(PX, 0, GL_RGBA, 48, 48, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                                       &lim_npot, NULL), 0);
    check_gl_error(tex(PX, 0, GL_RGBA, 0, 0, 0), 0);                /* the null texture */
    check_gl_error(tex(PX, 0, GL_RGBA, 1, 1, 1), GL_INVALID_VALUE); /* interior -1 */
    check_gl_error(tex(PX, 0, GL_RGBA, -4, -4, 0), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 0, GL_RGBA, 64, 64, 2), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 0, GL_RGBA, 64, 64, -1), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 0, GL_RGBA, 0x7fffffff, 0x7fffffff, 1), GL_INVALID_VALUE);
}

static void test_formats(void)
{
    /* GL 1.0's component counts 1..4, as GLU and old programs pass them. */
    for (int n = 1; n <= 4; n++)
        check_gl_error(tex(PX, 0, n, 16, 16, 0), 0);
    check_gl_error(cs_teximage2d_error(PX, 0, 3, 16, 16, 0, GL_BGR, GL_UNSIGNED_BYTE, &lim, NULL), 0);
    check_gl_error(tex(PX, 0, 0, 16, 16, 0), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 0, 5, 16, 16, 0), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 0, 0x1234, 16, 16, 0), GL_INVALID_VALUE);
    check_gl_error(tex(PX, 0, GL_RGB8, 16, 16, 0), 0);
    check_gl_error(tex(PX, 0, GL_LUMINANCE_ALPHA, 16, 16, 0), 0);
    check_gl_error(tex(PX, 0, GL_INTENSITY16, 16, 16, 0), 0);
    CHECK_INT(cs_internal_format_legal(GL_R3_G3_B2), 1);
    CHECK_INT(cs_internal_format_legal(GL_RGBA), 1);
    CHECK_INT(cs_internal_format_legal(GL_RGBA32F), 0);             /* beyond GL 2.1 */
    CHECK_INT(cs_internal_format_legal(-1), 0);

#define PIX(fmt, type, ifmt) \
    cs_teximage2d_error(PX, 0, ifmt, 16, 16, 0, fmt, type, &lim, NULL)
    check_gl_error(PIX(GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, GL_RGBA), GL_INVALID_ENUM);
    check_gl_error(PIX(0x1234, GL_UNSIGNED_BYTE, GL_RGBA), GL_INVALID_ENUM);
    check_gl_error(PIX(GL_RGBA, 0x1234, GL_RGBA), GL_INVALID_ENUM);
    check_gl_error(PIX(GL_RGBA, GL_BITMAP, GL_RGBA), GL_INVALID_ENUM);
    check_gl_error(PIX(GL_COLOR_INDEX, GL_BITMAP, GL_RGBA), 0);
    check_gl_error(PIX(GL_RGB, GL_UNSIGNED_SHORT_5_6_5, GL_RGB), 0);
    check_gl_error(PIX(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GL_RGB), GL_INVALID_OPERATION);
    check_gl_error(PIX(GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_RGBA), 0);
    check_gl_error(PIX(GL_RGB, GL_UNSIGNED_INT_8_8_8_8, GL_RGBA), GL_INVALID_OPERATION);
    check_gl_error(PIX(GL_DEPTH_COMPONENT, GL_FLOAT, GL_DEPTH_COMPONENT24), 0);
    check_gl_error(PIX(GL_DEPTH_COMPONENT, GL_FLOAT, GL_RGBA), GL_INVALID_OPERATION);
    check_gl_error(PIX(GL_RGBA, GL_FLOAT, GL_DEPTH_COMPONENT), GL_INVALID_OPERATION);
    /* Support is decided last: an oversized face with a packing error is INVALID_OPERATION,
     * like the same proxy (which must not answer "unsupported" to a wrong call). */
    check_gl_error(cs_teximage2d_error(PX, 0, GL_RGBA, 1024, 1024, 0, GL_RGBA,
                                       GL_UNSIGNED_SHORT_5_6_5, &lim, NULL), GL_INVALID_OPERATION);
    check_gl_error(cs_teximage2d_error(PROXY, 0, GL_RGBA, 1024, 1024, 0, GL_RGBA,
                                       GL_UNSIGNED_SHORT_5_6_5, &lim, NULL), GL_INVALID_OPERATION);
    /* Which error of several a call reports is the implementation's; the host's (Mesa 22.3,
     * llvmpipe and softpipe alike) order: the level's range, the border and a negative size
     * first, then the enums, then the other value errors (non-square, internal format). */
    check_gl_error(cs_teximage2d_error(PX, -1, GL_RGBA, 16, 8, 0, 0x1234, GL_UNSIGNED_BYTE, &lim,
                                       NULL), GL_INVALID_VALUE);
    check_gl_error(cs_teximage2d_error(PX, 0, GL_RGBA, 16, 16, 2, 0x1234, GL_UNSIGNED_BYTE, &lim,
                                       NULL), GL_INVALID_VALUE);
    check_gl_error(cs_teximage2d_error(PX, 0, GL_RGBA, -1, -1, 0, 0x1234, GL_UNSIGNED_BYTE, &lim,
                                       NULL), GL_INVALID_VALUE);
    check_gl_error(cs_teximage2d_error(PX, 0, GL_RGBA, 16, 8, 0, 0x1234, GL_UNSIGNED_BYTE, &lim,
                                       NULL), GL_INVALID_ENUM);
    check_gl_error(cs_teximage2d_error(PX, 0, 7, 16, 16, 0, GL_RGBA, 0x1234, &lim, NULL),
                   GL_INVALID_ENUM);
    check_gl_error(cs_copyteximage2d_error(PX, 20, 3, 16, 16, 0, &lim), GL_INVALID_VALUE);
    check_gl_error(cs_copyteximage2d_error(PX, 0, 0x1234, -1, -1, 0, &lim), GL_INVALID_ENUM);
}

static void test_targets(void)
{
    check_gl_error(tex(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 16, 16, 0), GL_INVALID_ENUM);
    check_gl_error(tex(GL_TEXTURE_3D, 0, GL_RGBA, 16, 16, 0), GL_INVALID_ENUM);
    check_gl_error(tex(GL_TEXTURE_1D, 0, GL_RGBA, 16, 16, 0), GL_INVALID_ENUM);
    check_gl_error(tex(0x851C, 0, GL_RGBA, 16, 16, 0), GL_INVALID_ENUM);   /* MAX_CUBE_MAP_... */
    check_gl_error(tex(0x8514, 0, GL_RGBA, 16, 16, 0), GL_INVALID_ENUM);
    check_gl_error(cs_teximage2d_error(PX, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL,
                                       NULL), GL_INVALID_ENUM);
}

static void test_proxy(void)
{
    unsigned err;
    CHECK(proxy_ok(0, GL_RGBA, 64, 64, 0, &lim, &err) == 1 && err == 0, "64x64");
    CHECK(proxy_ok(0, GL_RGBA, 512, 512, 0, &lim, &err) == 1 && err == 0, "512x512");
    CHECK(proxy_ok(0, GL_RGBA, 514, 514, 1, &lim, &err) == 1 && err == 0, "514x514 border 1");
    /* Not supported, and no error: too big, not square, not 2^n. */
    CHECK(proxy_ok(0, GL_RGBA, 1024, 1024, 0, &lim, &err) == 0 && err == 0, "1024: %d", err);
    CHECK(proxy_ok(0, GL_RGBA, 64, 32, 0, &lim, &err) == 0 && err == 0, "64x32: %d", err);
    CHECK(proxy_ok(0, GL_RGBA, 48, 48, 0, &lim, &err) == 0 && err == 0, "48: %d", err);
    CHECK(proxy_ok(0, GL_RGBA, 48, 48, 0, &lim_npot, &err) == 1 && err == 0, "48 with npot");
    CHECK(proxy_ok(9, GL_RGBA, 2, 2, 0, &lim, &err) == 0 && err == 0, "level 9, 2x2");
    CHECK(proxy_ok(9, GL_RGBA, 1, 1, 0, &lim, &err) == 1 && err == 0, "level 9, 1x1");
    /* Errors even for the proxy, and then no answer. */
    CHECK(proxy_ok(10, GL_RGBA, 1, 1, 0, &lim, &err) == 0 && err == GL_INVALID_VALUE, "level 10");
    CHECK(proxy_ok(-1, GL_RGBA, 1, 1, 0, &lim, &err) == 0 && err == GL_INVALID_VALUE, "level -1");
    CHECK(proxy_ok(0, GL_RGBA, 64, 64, 2, &lim, &err) == 0 && err == GL_INVALID_VALUE, "border 2");
    CHECK(proxy_ok(0, 7, 64, 64, 0, &lim, &err) == 0 && err == GL_INVALID_VALUE, "format 7");
    CHECK(proxy_ok(0, 3, 64, 64, 0, &lim, &err) == 1 && err == 0, "format 3");
    /* PROXY_TEXTURE_2D measures against MAX_TEXTURE_SIZE. */
    int ok = -1;
    check_gl_error(cs_teximage2d_error(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1024, 512, 0, GL_RGBA,
                                       GL_UNSIGNED_BYTE, &lim, &ok), 0);
    CHECK_INT(ok, 1);
    check_gl_error(cs_teximage2d_error(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 2048, 2048, 0, GL_RGBA,
                                       GL_UNSIGNED_BYTE, &lim, &ok), 0);
    CHECK_INT(ok, 0);
}

/* The proxy's one answer is the six faces' answer: proxy supported <=> every face accepts the
 * same arguments without error; proxy refused (no error) <=> every face gives INVALID_VALUE. */
static void test_proxy_all_six(void)
{
    struct rng r = { 5 };
    static const int sizes[] = { 0, 1, 2, 3, 4, 16, 17, 18, 63, 64, 66, 256, 512, 513, 514, 1024 };
    const int ns = sizeof sizes / sizeof sizes[0];
    for (int n = 0; n < 50000; n++) {
        int level = rng_below(&r, 13) - 1, w = sizes[rng_below(&r, ns)];
        int h = rng_below(&r, 3) ? w : sizes[rng_below(&r, ns)], border = rng_below(&r, 4) - 1;
        const struct cs_tex_limits *l = rng_below(&r, 2) ? &lim : &lim_npot;
        int ok = -1;
        unsigned perr = cs_teximage2d_error(PROXY, level, GL_RGBA, w, h, border, GL_RGBA,
                                            GL_UNSIGNED_BYTE, l, &ok);
        for (unsigned f = 0; f < 6; f++) {
            unsigned ferr = cs_teximage2d_error(PX + f, level, GL_RGBA, w, h, border, GL_RGBA,
                                                GL_UNSIGNED_BYTE, l, NULL);
            if (perr)
                CHECK(ferr == perr, "level %d %dx%d b %d: proxy %x face %x", level, w, h, border,
                      perr, ferr);
            else if (ok)
                CHECK(ferr == 0, "level %d %dx%d b %d: proxy ok, face %x", level, w, h, border, ferr);
            else
                CHECK(ferr == GL_INVALID_VALUE, "level %d %dx%d b %d: proxy refused, face %x",
                      level, w, h, border, ferr);
        }
    }
}

static void test_copyteximage(void)
{
    check_gl_error(cs_copyteximage2d_error(PX, 0, GL_RGBA, 64, 64, 0, &lim), 0);
    check_gl_error(cs_copyteximage2d_error(PX + 5, 0, GL_RGB8, 64, 32, 0, &lim), GL_INVALID_VALUE);
    check_gl_error(cs_copyteximage2d_error(GL_TEXTURE_2D, 0, GL_RGB8, 64, 32, 0, &lim), 0);
    check_gl_error(cs_copyteximage2d_error(PX, 0, 3, 64, 64, 0, &lim), GL_INVALID_ENUM);
    check_gl_error(cs_copyteximage2d_error(PX, 0, 0x1234, 64, 64, 0, &lim), GL_INVALID_ENUM);
    check_gl_error(cs_copyteximage2d_error(PROXY, 0, GL_RGBA, 64, 64, 0, &lim), GL_INVALID_ENUM);
    check_gl_error(cs_copyteximage2d_error(PX, -1, GL_RGBA, 64, 64, 0, &lim), GL_INVALID_VALUE);
    check_gl_error(cs_copyteximage2d_error(PX, 0, GL_RGBA, 1024, 1024, 0, &lim), GL_INVALID_VALUE);
    check_gl_error(cs_copyteximage2d_error(PX, 0, GL_RGBA, 64, 64, 3, &lim), GL_INVALID_VALUE);
}

static void test_max_interior(void)
{
    CHECK_INT(cs_tex_max_interior_at_level(512, 0), 512);
    CHECK_INT(cs_tex_max_interior_at_level(512, 9), 1);
    CHECK_INT(cs_tex_max_interior_at_level(512, 10), -1);
    CHECK_INT(cs_tex_max_interior_at_level(512, -1), -1);
    CHECK_INT(cs_tex_max_interior_at_level(1000, 0), 512);     /* k = floor(log2 1000) = 9 */
    CHECK_INT(cs_tex_max_interior_at_level(16, 2), 4);         /* the EXT's minimum, 16 */
    CHECK_INT(cs_tex_max_interior_at_level(0, 0), 1);
    CHECK_INT(cs_tex_max_interior_at_level(-5, 0), 1);         /* nonsense limits: k = 0 */
    CHECK_INT(cs_tex_max_interior_at_level(0x7fffffff, 30), 1);
}

int main(void)
{
    test_face_targets();
    test_formats();
    test_targets();
    test_proxy();
    test_proxy_all_six();
    test_copyteximage();
    test_max_interior();
    return check_done("test_teximage");
}
