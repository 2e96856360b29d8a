/* SPDX-License-Identifier: MIT */
/** \file teximage.c — TexImage2D / CopyTexImage2D argument validation and cube proxy acceptance (GL 1.2 3.8.1-3.8.2, EXT_texture_cube_map 3.8.1/3.8.7). */
#include "core_util.h"
#include "cs_cube.h"
#include "cs_texture.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stddef.h>

/* GL 1.2, 3.8.1, Table 3.15 (base) and 3.16 (sized) internal formats, GL 1.3 generic
 * compressed, GL 1.4 depth, GL 2.1 sRGB; 1..4 are GL 1.0's component counts. */
static const int internal_formats[] = {
    1, 2, 3, 4,
    GL_ALPHA, GL_ALPHA4, GL_ALPHA8, GL_ALPHA12, GL_ALPHA16,
    GL_LUMINANCE, GL_LUMINANCE4, GL_LUMINANCE8, GL_LUMINANCE12, GL_LUMINANCE16,
    GL_LUMINANCE_ALPHA, GL_LUMINANCE4_ALPHA4, GL_LUMINANCE6_ALPHA2, GL_LUMINANCE8_ALPHA8,
    GL_LUMINANCE12_ALPHA4, GL_LUMINANCE12_ALPHA12, GL_LUMINANCE16_ALPHA16,
    GL_INTENSITY, GL_INTENSITY4, GL_INTENSITY8, GL_INTENSITY12, GL_INTENSITY16,
    GL_R3_G3_B2, GL_RGB, GL_RGB4, GL_RGB5, GL_RGB8, GL_RGB10, GL_RGB12, GL_RGB16,
    GL_RGBA, GL_RGBA2, GL_RGBA4, GL_RGB5_A1, GL_RGBA8, GL_RGB10_A2, GL_RGBA12, GL_RGBA16,
    GL_COMPRESSED_ALPHA, GL_COMPRESSED_LUMINANCE, GL_COMPRESSED_LUMINANCE_ALPHA,
    GL_COMPRESSED_INTENSITY, GL_COMPRESSED_RGB, GL_COMPRESSED_RGBA,
    GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32,
    GL_SRGB, GL_SRGB8, GL_SRGB_ALPHA, GL_SRGB8_ALPHA8, GL_SLUMINANCE, GL_SLUMINANCE8,
    GL_SLUMINANCE_ALPHA, GL_SLUMINANCE8_ALPHA8, GL_COMPRESSED_SRGB, GL_COMPRESSED_SRGB_ALPHA,
    GL_COMPRESSED_SLUMINANCE, GL_COMPRESSED_SLUMINANCE_ALPHA,
};

static const unsigned depth_internal_formats[] = {
    GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32,
};

/* GL 1.2, 3.6.4, Table 3.6 (formats) and 3.5 (types), with BGR/BGRA of GL 1.2. */
static const unsigned pixel_formats[] = {
    GL_COLOR_INDEX, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_RGB, GL_RGBA, GL_BGR, GL_BGRA,
    GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_DEPTH_COMPONENT,
};

/* Each type with the formats it may be used with (0: any format). */
#define ANY_FORMAT 0u
#define RGB_ONLY   1u
#define RGBA_BGRA  2u
static const struct {
    unsigned type;
    unsigned formats;
} pixel_types[] = {
    { GL_UNSIGNED_BYTE, ANY_FORMAT }, { GL_BYTE, ANY_FORMAT }, { GL_BITMAP, ANY_FORMAT },
    { GL_UNSIGNED_SHORT, ANY_FORMAT }, { GL_SHORT, ANY_FORMAT },
    { GL_UNSIGNED_INT, ANY_FORMAT }, { GL_INT, ANY_FORMAT }, { GL_FLOAT, ANY_FORMAT },
    /* GL 1.2, 3.6.4: "UNSIGNED_BYTE_3_3_2 ... must be used with RGB", the four-component
     * packed types with RGBA or BGRA; other formats: INVALID_OPERATION. */
    { GL_UNSIGNED_BYTE_3_3_2, RGB_ONLY }, { GL_UNSIGNED_BYTE_2_3_3_REV, RGB_ONLY },
    { GL_UNSIGNED_SHORT_5_6_5, RGB_ONLY }, { GL_UNSIGNED_SHORT_5_6_5_REV, RGB_ONLY },
    { GL_UNSIGNED_SHORT_4_4_4_4, RGBA_BGRA }, { GL_UNSIGNED_SHORT_4_4_4_4_REV, RGBA_BGRA },
    { GL_UNSIGNED_SHORT_5_5_5_1, RGBA_BGRA }, { GL_UNSIGNED_SHORT_1_5_5_5_REV, RGBA_BGRA },
    { GL_UNSIGNED_INT_8_8_8_8, RGBA_BGRA }, { GL_UNSIGNED_INT_8_8_8_8_REV, RGBA_BGRA },
    { GL_UNSIGNED_INT_10_10_10_2, RGBA_BGRA }, { GL_UNSIGNED_INT_2_10_10_10_REV, RGBA_BGRA },
};

static int in_list(unsigned v, const unsigned *list, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (list[k] == v)
            return 1;
    return 0;
}

int cs_internal_format_legal(int internal_format)
{
    for (size_t k = 0; k < CS_COUNT(internal_formats); k++)
        if (internal_formats[k] == internal_format)
            return 1;
    return 0;
}

static int is_depth_internal(int internal_format)
{
    return in_list((unsigned)internal_format, depth_internal_formats,
                   CS_COUNT(depth_internal_formats));
}

int cs_tex_max_interior_at_level(int max_size, int level)
{
    int k = cs_floor_log2(max_size);
    if (level < 0 || level > k)
        return -1;
    return 1 << (k - level);
}

/* 0 (the null texture) or a power of two. */
static int zero_or_pot(long long v)
{
    return v >= 0 && (v & (v - 1)) == 0;
}

/* The format/type part of TexImage: INVALID_ENUM for unknown enums and BITMAP misuse, then
 * INVALID_OPERATION for packed types or depth formats that do not fit.  `value_error` is the
 * INVALID_VALUE found in between (enums are reported first, operations last). */
static unsigned pixel_error(unsigned format, unsigned type, int internal_format,
                            unsigned value_error)
{
    size_t t = 0;
    while (t < CS_COUNT(pixel_types) && pixel_types[t].type != type)
        t++;
    if (!in_list(format, pixel_formats, CS_COUNT(pixel_formats)) || t == CS_COUNT(pixel_types))
        return GL_INVALID_ENUM;
    /* GL 1.2, 3.6.3: "If type is BITMAP ... format must be COLOR_INDEX or STENCIL_INDEX";
     * STENCIL_INDEX is no TexImage format. */
    if (type == GL_BITMAP && format != GL_COLOR_INDEX)
        return GL_INVALID_ENUM;
    if (value_error)
        return value_error;
    unsigned need = pixel_types[t].formats;
    if ((need == RGB_ONLY && format != GL_RGB) ||
        (need == RGBA_BGRA && format != GL_RGBA && format != GL_BGRA))
        return GL_INVALID_OPERATION;
    /* GL 1.4, 3.8.1: DEPTH_COMPONENT data only for depth internal formats, and back. */
    if ((format == GL_DEPTH_COMPONENT) != is_depth_internal(internal_format))
        return GL_INVALID_OPERATION;
    return 0;
}

enum target_kind { KIND_BAD, KIND_2D, KIND_PROXY_2D, KIND_FACE, KIND_PROXY_CUBE };

static enum target_kind kind_of(unsigned target)
{
    if (cs_cube_face_from_target(target) >= 0)
        return KIND_FACE;
    switch (target) {
    case GL_TEXTURE_2D: return KIND_2D;
    case GL_PROXY_TEXTURE_2D: return KIND_PROXY_2D;
    case GL_PROXY_TEXTURE_CUBE_MAP: return KIND_PROXY_CUBE;
    default: return KIND_BAD;
    }
}

/* Level, border and shape checks shared by TexImage2D and CopyTexImage2D: returns the
 * INVALID_VALUE they raise or 0, and stores whether the implementation supports the size.  An
 * unsupported size is decided last, after every other error: for a proxy it is the answer,
 * otherwise it is one more INVALID_VALUE. */
static unsigned size_error(enum target_kind kind, int level, int width, int height, int border,
                           const struct cs_tex_limits *lim, int *supported)
{
    int cube = kind == KIND_FACE || kind == KIND_PROXY_CUBE;
    int max = cube ? lim->max_cube_map_texture_size : lim->max_texture_size;
    int bound = cs_tex_max_interior_at_level(max, level);
    long long wi = (long long)width - 2LL * border, hi = (long long)height - 2LL * border;
    *supported = 0;
    if (bound < 0 || (border != 0 && border != 1) || wi < 0 || hi < 0)
        return GL_INVALID_VALUE;
    /* EXT 3.8.1: "When the target parameter to TexImage2D is one of the six cube map 2D image
     * targets, the error INVALID_VALUE is generated if the width and height parameters are not
     * equal."  Counted with the size, so that a face target and the cube proxy always agree:
     * the face's INVALID_VALUE is the proxy's "not supported". */
    *supported = wi <= bound && hi <= bound &&
                 (lim->npot || (zero_or_pot(wi) && zero_or_pot(hi))) &&
                 (!cube || width == height);
    return 0;
}

static int is_proxy(enum target_kind kind)
{
    return kind == KIND_PROXY_2D || kind == KIND_PROXY_CUBE;
}

/* Which of several errors a command reports is the implementation's choice (the GL names each
 * error, not their order).  The layer stands in for the host, and Mesa checks the level's range
 * and the border before the enums (then, for TexImage2D, a negative width or height), so these
 * come first here too (regress/clip-teximage-level-before-type, seed 5655). */
static int early_value_error(enum target_kind kind, int level, int border,
                             const struct cs_tex_limits *lim)
{
    int cube = kind == KIND_FACE || kind == KIND_PROXY_CUBE;
    int max = cube ? lim->max_cube_map_texture_size : lim->max_texture_size;
    return cs_tex_max_interior_at_level(max, level) < 0 || (border != 0 && border != 1);
}

unsigned cs_teximage2d_error(unsigned target, int level, int internal_format, int width,
                             int height, int border, unsigned format, unsigned type,
                             const struct cs_tex_limits *limits, int *proxy_supported)
{
    enum target_kind kind = kind_of(target);
    int supported = 0;
    unsigned err;
    if (proxy_supported)
        *proxy_supported = 0;
    if (kind == KIND_BAD || !limits)
        return GL_INVALID_ENUM;
    if (early_value_error(kind, level, border, limits) || width < 0 || height < 0)
        return GL_INVALID_VALUE;
    if (!cs_internal_format_legal(internal_format))
        err = GL_INVALID_VALUE;   /* GL 1.2: "not 1, 2, 3, 4, or one of the accepted ..." */
    else
        err = size_error(kind, level, width, height, border, limits, &supported);
    err = pixel_error(format, type, internal_format, err);
    if (!err && !supported && !is_proxy(kind))
        err = GL_INVALID_VALUE;
    if (!err && proxy_supported)
        *proxy_supported = supported;
    return err;
}

unsigned cs_copyteximage2d_error(unsigned target, int level, int internal_format, int width,
                                 int height, int border, const struct cs_tex_limits *limits)
{
    enum target_kind kind = kind_of(target);
    int supported;
    if ((kind != KIND_2D && kind != KIND_FACE) || !limits)
        return GL_INVALID_ENUM;
    if (early_value_error(kind, level, border, limits))
        return GL_INVALID_VALUE;
    /* GL 1.3, 3.8.2: "internalformat may not be specified as 1, 2, 3, or 4.  An invalid value
     * specified for internalformat generates the error INVALID_ENUM." */
    if ((internal_format >= 1 && internal_format <= 4) ||
        !cs_internal_format_legal(internal_format))
        return GL_INVALID_ENUM;
    unsigned err = size_error(kind, level, width, height, border, limits, &supported);
    return err ? err : supported ? 0 : GL_INVALID_VALUE;
}
