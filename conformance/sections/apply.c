/* SPDX-License-Identifier: MIT */
/** \file apply.c — 3.8.10 "Texture Application": face selection, (s,t) per face, priority.
 *
 * Probe directions are placed with cm_dir_for_face_st (so they land well inside texels), but
 * every expected colour is computed forward from the direction with the spec's table
 * (cm_select_faces, cm_face_st), after the judge's own texture matrix where there is one.
 */
#include "render.h"

#include <math.h>

#define SEC_APPLY "3.8.10 Texture Application"
#define TABLE_QUOTE                                                                             \
    "the interpolated per-fragment (s,t,r) selects one of the cube map face's 2D image based "  \
    "on the largest magnitude coordinate direction (the major axis direction). ... "             \
    "+rx TEXTURE_CUBE_MAP_POSITIVE_X_EXT sc=-rz tc=-ry ma=rx; -rx NEGATIVE_X +rz -ry rx; "       \
    "+ry POSITIVE_Y +rx +rz ry; -ry NEGATIVE_Y +rx -rz ry; +rz POSITIVE_Z +rx -ry rz; "          \
    "-rz NEGATIVE_Z -rx -ry rz ... s = ( sc/|ma| + 1 ) / 2, t = ( tc/|ma| + 1 ) / 2"
#define PRIORITY_QUOTE                                                                          \
    "If the cube map texture and any of the three-, two-, or one-dimensional textures is "      \
    "enabled, then cube map texturing is used."
#define Q_QUOTE                                                                                 \
    "For cube map texturing, the (s,t,r) texture coordinates are treated as a direction vector " \
    "(rx,ry,rz) emanating from the center of a cube.  (The q coordinate can be ignored since it " \
    "merely scales the vector without affecting the direction.)"

enum { GRID = 8, CELL = CT_W / GRID };   /* 64 probe cells of 8x8 pixels */

/* The texture coordinates of probe k (0..63) for face f: an 8x8 grid of (s,t) over the face,
 * at texel centres of a 4x4 face (each texel twice), with |ma| varying from 0.01 to 100. */
static void probe_direction(int f, int k, double r[3])
{
    static const double scale[4] = { 1.0, 0.01, 7.5, 100.0 };
    int i = k % GRID, j = k / GRID;
    double s = ((i / 2) + 0.5 + 0.2 * ((i % 2) ? 1 : -1)) / 4.0;
    double t = ((j / 2) + 0.5 + 0.2 * ((j % 2) ? -1 : 1)) / 4.0;
    cm_dir_for_face_st(f, s, t, r);
    for (int c = 0; c < 3; c++)
        r[c] *= scale[(i + j) % 4];
}

/* Draws the 64 probes of face f as constant-direction cells; the expectation goes through
 * the texture matrix tm (NULL: identity) and the spec's table. */
static void draw_probes(struct ct_expect *e, int f, enum ct_pattern p, const cm_mat4 tm)
{
    for (int k = 0; k < GRID * GRID; k++) {
        double r[3], v[4], out[4];
        int x0 = (k % GRID) * CELL, y0 = (k / GRID) * CELL;
        probe_direction(f, k, r);
        ct_quad_dir(x0, y0, x0 + CELL, y0 + CELL, r);
        v[0] = r[0]; v[1] = r[1]; v[2] = r[2]; v[3] = 1.0;
        if (tm)
            cm_xform4(tm, v, out);
        else
            out[0] = v[0], out[1] = v[1], out[2] = v[2];
        for (int y = y0; y < y0 + CELL; y++)
            for (int x = x0; x < x0 + CELL; x++)
                ct_expect_cube(e, x, y, p, 4, 0, out);
    }
}

static void face_probes(int f, enum ct_pattern p, const char *label)
{
    struct ct_expect *e = ct_expect_new();
    ct_window_projection();
    ct_make_cube(p, 4, 1);
    glEnable(GL_TEXTURE_CUBE_MAP_EXT);
    draw_probes(e, f, p, NULL);
    check_gl_error(GL_NO_ERROR);
    ct_compare(e, 1, CT_W * CT_H * 9 / 10, label);
}

/* ---- each face hit by known directions, and its (s,t) orientation --------------------------- */

static void face_selection(const struct ct_test *t)
{
    face_probes(t->param, CT_PAT_SOLID, "faces");
}

static void face_orientation(const struct ct_test *t)
{
    face_probes(t->param, CT_PAT_TEXELS, "texels");
}

#define FACE_CASES(face, F)                                                                   \
    CT_TEST_P(apply, selects_##face, face_selection, F, CT_RENDER, SEC_APPLY, TABLE_QUOTE);   \
    CT_TEST_P(apply, orientation_##face, face_orientation, F, CT_RENDER, SEC_APPLY, TABLE_QUOTE)
FACE_CASES(positive_x, CM_PX);
FACE_CASES(negative_x, CM_NX);
FACE_CASES(positive_y, CM_PY);
FACE_CASES(negative_y, CM_NY);
FACE_CASES(positive_z, CM_PZ);
FACE_CASES(negative_z, CM_NZ);

CT_TEST(apply, per_fragment_selection_across_faces, CT_RENDER, SEC_APPLY,
        "At texture application time, the interpolated per-fragment (s,t,r) selects one of the "
        "cube map face's 2D image based on the largest magnitude coordinate direction (the "
        "major axis direction).")
{
    /* Two quads whose (s,t,r) is an affine function of window position, sweeping across
     * +Z / -Z and the four faces around each.  Pixels near seams and texel edges are not
     * judged; every other pixel's face and texel follow from its own direction. */
    struct ct_expect *e = ct_expect_new();
    ct_window_projection();
    ct_make_cube(CT_PAT_TEXELS, 8, 1);
    glEnable(GL_TEXTURE_CUBE_MAP_EXT);
    for (int half = 0; half < 2; half++) {
        const double rz = half ? -0.7 : 0.8;
        const double dx[3] = { 3.1 / CT_W, 0.4 / CT_W, 0 }, dy[3] = { -0.3 / CT_H, 2.9 / CT_H, 0 };
        const double o[3] = { -1.6 + 0.3 * half, -1.45 - 0.4 * half - dy[1] * 32 * half, rz };
        ct_quad_field(0, half * 32, CT_W, half * 32 + 32, o, dx, dy);
        for (int y = half * 32; y < half * 32 + 32; y++)
            for (int x = 0; x < CT_W; x++) {
                double r[3];
                for (int c = 0; c < 3; c++)
                    r[c] = o[c] + (x + 0.5) * dx[c] + (y + 0.5) * dy[c];
                ct_expect_cube(e, x, y, CT_PAT_TEXELS, 8, 0, r);
            }
    }
    check_gl_error(GL_NO_ERROR);
    ct_compare(e, 1, CT_W * CT_H * 6 / 10, "field");
}

/* ---- ties and degenerate directions ---------------------------------------------------------- */

CT_TEST(apply, ties_between_major_axes, CT_RENDER, SEC_APPLY " (OpenGL 1.3, 3.8.6)",
        "selects one of the cube map face's 2D image based on the largest magnitude coordinate "
        "direction ... [OpenGL 1.3: If two or more coordinates have the identical magnitude, the "
        "implementation may define the rule to disambiguate this situation.]")
{
    /* Every exact two- and three-way tie: any tied face, at its seam texel, is accepted. */
    static const double dirs[][3] = {
        { 1, 1, 0.3 }, { -1, 1, -0.4 }, { 1, -1, 0.2 }, { -1, -1, -0.6 },
        { 1, 0.3, 1 }, { -1, -0.2, 1 }, { 0.55, 1, -1 }, { 0.1, -1, -1 },
        { 0.7, 2, 2 }, { 3, -0.5, -3 }, { 1, 1, 1 }, { -1, 1, 1 }, { 1, -1, 1 },
        { 1, 1, -1 }, { -1, -1, 1 }, { -1, 1, -1 }, { 1, -1, -1 }, { -1, -1, -1 },
    };
    struct ct_expect *e = ct_expect_new();
    ct_window_projection();
    ct_make_cube(CT_PAT_TEXELS, 4, 1);
    glEnable(GL_TEXTURE_CUBE_MAP_EXT);
    for (size_t k = 0; k < sizeof dirs / sizeof dirs[0]; k++) {
        int x0 = (int)(k % 6) * 10, y0 = (int)(k / 6) * 10;
        ct_quad_dir(x0, y0, x0 + 10, y0 + 10, dirs[k]);
        for (int y = y0; y < y0 + 10; y++)
            for (int x = x0; x < x0 + 10; x++)
                ct_expect_cube(e, x, y, CT_PAT_TEXELS, 4, 0, dirs[k]);
    }
    check_gl_error(GL_NO_ERROR);
    ct_compare(e, 1, CT_W * CT_H, "ties");
}

CT_TEST(apply, zero_direction_does_not_stop_the_gl, CT_RENDER, SEC_APPLY,
        "If |ma| is zero or very nearly zero, the results of the above two equations need not be "
        "defined (though the result may not lead to GL interruption or termination).")
{
    /* (0,0,0) and a denormal-small direction: any colour, but no error, and the GL goes on
     * to draw the next primitive correctly. */
    struct ct_expect *e = ct_expect_new();
    ct_window_projection();
    ct_make_cube(CT_PAT_TEXELS, 4, 1);
    glEnable(GL_TEXTURE_CUBE_MAP_EXT);
    const double zero[3] = { 0, 0, 0 }, tiny[3] = { 1e-39, -1e-40, 1e-41 };
    ct_quad_dir(0, 0, 32, 32, zero);
    ct_quad_dir(32, 0, 64, 32, tiny);
    for (int y = 0; y < 32; y++)
        for (int x = 0; x < 64; x++)
            ct_expect_dont_care(e, x, y);
    check_gl_error(GL_NO_ERROR);
    double r[3];
    cm_dir_for_face_st(CM_NY, 0.35, 0.85, r);
    ct_quad_dir(0, 32, 64, 64, r);
    for (int y = 32; y < 64; y++)
        for (int x = 0; x < 64; x++)
            ct_expect_cube(e, x, y, CT_PAT_TEXELS, 4, 0, r);
    check_gl_error(GL_NO_ERROR);
    ct_compare(e, 1, CT_W * CT_H / 2, "after");
}

/* ---- q, and the texture matrix ----------------------------------------------------------------- */

/* All six faces' probes, 2x2 cells each... through texture matrix tm (also loaded into GL). */
static void matrix_probes(const cm_mat4 tm, double q, const char *label)
{
    struct ct_expect *e = ct_expect_new();
    ct_window_projection();
    ct_make_cube(CT_PAT_TEXELS, 4, 1);
    glEnable(GL_TEXTURE_CUBE_MAP_EXT);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixd(tm);
    glMatrixMode(GL_MODELVIEW);
    for (int f = 0; f < 6; f++)
        for (int k = 0; k < 16; k++) {
            double r[3], v[4], out[4];
            int x0 = (f % 3) * 20 + (k % 4) * 5, y0 = (f / 3) * 24 + (k / 4) * 5;
            cm_dir_for_face_st(f, ((k % 4) + 0.5) / 4.0, ((k / 4) + 0.5) / 4.0, r);
            ct_quad_dir4(x0, y0, x0 + 5, y0 + 5, r[0] * q, r[1] * q, r[2] * q, q);
            v[0] = r[0] * q; v[1] = r[1] * q; v[2] = r[2] * q; v[3] = q;
            cm_xform4(tm, v, out);   /* (s, t, r) of the result is the direction; q ignored */
            for (int y = y0; y < y0 + 5; y++)
                for (int x = x0; x < x0 + 5; x++)
                    ct_expect_cube(e, x, y, CT_PAT_TEXELS, 4, 0, out);
        }
    check_gl_error(GL_NO_ERROR);
    ct_compare(e, 1, CT_W * CT_H * 8 / 10, label);
}

CT_TEST(apply, texture_matrix_rotates_direction, CT_RENDER, SEC_APPLY " / 2.10.2",
        "the texture matrix must be used to rotate the computed texgen-computed reflection or "
        "normal vector texture coordinates to match the orientation of the cube map. ... "
        "For cube map texturing, the (s,t,r) texture coordinates are treated as a direction "
        "vector (rx,ry,rz)")
{
    cm_mat4 tm;
    cm_identity(tm);
    cm_rotate(tm, 90.0, 0.0, 1.0, 0.0);
    cm_rotate(tm, 33.0, 1.0, -2.0, 0.5);
    matrix_probes(tm, 1.0, "rotated");
}

CT_TEST(apply, texture_matrix_nonuniform_scale, CT_RENDER, SEC_APPLY " / 2.10.2",
        "For cube map texturing, the (s,t,r) texture coordinates are treated as a direction "
        "vector (rx,ry,rz) emanating from the center of a cube. ... selects one of the cube map "
        "face's 2D image based on the largest magnitude coordinate direction")
{
    /* A non-uniform scale and a translation in the texture matrix: the face is chosen from
     * the transformed (s,t,r), not from the coordinates given. */
    cm_mat4 tm;
    cm_identity(tm);
    cm_translate(tm, 0.3, -0.2, 0.1);
    cm_scale(tm, 1.0, 3.0, 0.5);
    matrix_probes(tm, 1.0, "scaled");
}

CT_TEST(apply, positive_q_ignored, CT_RENDER, SEC_APPLY, Q_QUOTE)
{
    /* q = 3 given with (s,t,r) = 3 d: the direction is still d. */
    cm_mat4 tm;
    cm_identity(tm);
    matrix_probes(tm, 3.0, "q3");
}

CT_TEST(apply, negative_q_ignored, CT_FINDING, SEC_APPLY, Q_QUOTE)
{
    /* glTexCoord4(-s, -t, -r, -1): the direction is (-s, -t, -r), looked up as such; an
     * implementation that divides by q samples the opposite face. */
    cm_mat4 tm;
    cm_identity(tm);
    matrix_probes(tm, -1.0, "qneg");
}

CT_TEST(apply, texture_matrix_negative_q, CT_FINDING, SEC_APPLY, Q_QUOTE)
{
    /* The texture matrix writes q = -2 (fourth row (0, 0, 0, -2)); (s,t,r) is unchanged. */
    cm_mat4 tm;
    cm_identity(tm);
    tm[15] = -2.0;
    matrix_probes(tm, 1.0, "qneg");
}

CT_TEST(apply, texture_matrix_zero_q, CT_FINDING, SEC_APPLY, Q_QUOTE)
{
    /* The texture matrix writes q = 0: the direction (s,t,r) is still perfectly defined. */
    cm_mat4 tm;
    cm_identity(tm);
    tm[15] = 0.0;
    matrix_probes(tm, 1.0, "qzero");
}

/* ---- enable priority, on every unit -------------------------------------------------------------- */

/* One-colour 1D and 3D textures for the priority tests. */
static void make_1d_3d(const unsigned char c[4])
{
    unsigned char img[4 * 4 * 4 * 4];
    for (int k = 0; k < 64; k++)
        for (int ch = 0; ch < 4; ch++)
            img[4 * k + ch] = c[ch];
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_1D, 31);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_3D, 32);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
}

enum { EN_1D = 1, EN_2D = 2, EN_3D = 4, CUBE_INCOMPLETE = 8, NO_CUBE = 16 };

static void set_targets(int flags, int on)
{
    void (*f)(GLenum) = on ? glEnable : glDisable;
    if (flags & EN_1D) f(GL_TEXTURE_1D);
    if (flags & EN_2D) f(GL_TEXTURE_2D);
    if (flags & EN_3D) f(GL_TEXTURE_3D);
    if (!(flags & NO_CUBE)) f(GL_TEXTURE_CUBE_MAP_EXT);
}

/* On each fixed-function unit in turn (alone enabled, REPLACE), the targets in flags are
 * enabled together with the cube map; a column of quads per unit samples each face. */
static void priority_on_every_unit(int flags, const char *label)
{
    struct ct_expect *e = ct_expect_new();
    const int units = ct_max_texture_units();
    const int w = CT_W / units;
    ct_window_projection();
    for (int u = 0; u < units; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        ct_make_2d(ct_color_2d);
        make_1d_3d(ct_color_2d);
        ct_make_cube(CT_PAT_TEXELS, 4, 1);
        if (flags & CUBE_INCOMPLETE)
            glTexImage2D(ct_face_target[CM_PZ], 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        set_targets(flags, 1);
        for (int f = 0; f < 6; f++) {
            double r[3];
            cm_dir_for_face_st(f, 0.6, 0.85, r);
            ct_quad_dir_unit(u * w, f * 10, (u + 1) * w, f * 10 + 10, GL_TEXTURE0 + u, r);
            for (int y = f * 10; y < f * 10 + 10; y++)
                for (int x = u * w; x < (u + 1) * w; x++) {
                    if (flags & CUBE_INCOMPLETE)
                        ct_expect_set(e, x, y, ct_untextured);
                    else if (flags & NO_CUBE)
                        ct_expect_set(e, x, y, ct_color_2d);
                    else
                        ct_expect_cube(e, x, y, CT_PAT_TEXELS, 4, 0, r);
                }
        }
        set_targets(flags | EN_1D | EN_2D | EN_3D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    check_gl_error(GL_NO_ERROR);
    ct_compare(e, 1, CT_W * CT_H * 9 / 10, label);
}

CT_TEST(apply, cube_over_1d_every_unit, CT_RENDER, SEC_APPLY, PRIORITY_QUOTE)
{
    priority_on_every_unit(EN_1D, "units");
}

CT_TEST(apply, cube_over_2d_every_unit, CT_RENDER, SEC_APPLY, PRIORITY_QUOTE)
{
    priority_on_every_unit(EN_2D, "units");
}

CT_TEST(apply, cube_over_3d_every_unit, CT_RENDER, SEC_APPLY, PRIORITY_QUOTE)
{
    priority_on_every_unit(EN_3D, "units");
}

CT_TEST(apply, cube_over_all_every_unit, CT_RENDER, SEC_APPLY, PRIORITY_QUOTE)
{
    priority_on_every_unit(EN_1D | EN_2D | EN_3D, "units");
}

CT_TEST(apply, disabled_cube_leaves_2d_every_unit, CT_RENDER, SEC_APPLY,
        "If both two- and one-dimensional textures are enabled, the two-dimensional texture is "
        "used. ... Otherwise, a texture value is found according to the parameter values of the "
        "currently bound texture image of the appropriate dimensionality.")
{
    /* The control for the tests above: cube disabled, 2D (and 1D) enabled: 2D is used. */
    priority_on_every_unit(EN_1D | EN_2D | NO_CUBE, "units");
}

CT_TEST(apply, incomplete_cube_beside_2d_disables_every_unit, CT_FINDING, SEC_APPLY " / 3.8.1",
        PRIORITY_QUOTE " ... If cube map texturing is enabled at the time a primitive is "
        "rasterized and if the set of six targets are not \"cube complete\", then it is as if "
        "texture mapping were disabled.")
{
    /* +Z made 8x8 while the rest are 4x4; a complete, orange 2D texture is enabled too.  The
     * cube map is the one used, and it is incomplete: the unit acts disabled (primary colour),
     * it does not fall back to the 2D texture. */
    priority_on_every_unit(EN_2D | CUBE_INCOMPLETE, "units");
}

CT_TEST(apply, modulate_with_primary_colour, CT_RENDER, SEC_APPLY,
        "This new (s,t) is used to find a texture value in the determined face's 2D texture "
        "image using the rules given in sections 3.8.5 and 3.8.6. [OpenGL 1.2, 3.8.9: MODULATE "
        "gives Cv = Cf Ct.]")
{
    /* The cube's texel is combined with the fragment like any texture value: MODULATE. */
    struct ct_expect *e = ct_expect_new();
    ct_window_projection();
    ct_make_cube(CT_PAT_TEXELS, 4, 1);
    glEnable(GL_TEXTURE_CUBE_MAP_EXT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    const unsigned char prim[4] = { 128, 255, 64, 255 };
    glColor4ubv(prim);
    for (int f = 0; f < 6; f++) {
        double r[3], cf[4], ct[4], out[4];
        unsigned char tex[4], want[4];
        cm_dir_for_face_st(f, 0.85, 0.1, r);
        ct_quad_dir(f * 10, 10, f * 10 + 10, 30, r);
        ct_pattern_texel(CT_PAT_TEXELS, f, 0, 4, 3, 0, tex);
        ct_rgba_to_double(prim, cf);
        ct_rgba_to_double(tex, ct);
        for (int c = 0; c < 4; c++)
            out[c] = cf[c] * ct[c];
        ct_double_to_rgba(out, want);
        ct_expect_rect(e, f * 10, 10, f * 10 + 10, 30, want);
    }
    check_gl_error(GL_NO_ERROR);
    ct_compare(e, 2, CT_W * CT_H, "modulate");
}

/* ---- wrap modes apply on the selected face ---------------------------------------------------- */

#define WRAP_QUOTE                                                                              \
    "the (s,t) ... is used to find a texture value in the determined face's two-dimensional "   \
    "texture image using the rules given in sections 3.8.5 through 3.8.7 (OpenGL 1.3, 3.8.6); " \
    "ARB_texture_cube_map issues: \"all OpenGL texture wrap modes should be supported though "  \
    "some modes are clearly inappropriate for cube maps\""

/* Each face 4x4: column i = 0 white, columns 1..3 black, GL_LINEAR, and one direction per quad
 * on +Z with s = 0.9375, t = 0.5 (rx = 0.875, ry = 0, rz = 1: sc = rx, tc = -ry).  Then
 * u = 4 s - 1/2 = 3.25: texels i0 = 3 and i1 = 4 with weight 1/4 for i1.  REPEAT wraps i1 to
 * column 0 (white): 0.25; CLAMP_TO_EDGE clamps it to column 3 (black): 0.  t = 0.5 sits
 * between rows 1 and 2, which are alike. */
static void wrap_probe(GLenum wrap, double expect, const char *label)
{
    unsigned char face[4][4][4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            unsigned char v = i == 0 ? 255 : 0;
            face[j][i][0] = face[j][i][1] = face[j][i][2] = v;
            face[j][i][3] = 255;
        }
    ct_window_projection();
    for (int f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X_EXT + (GLenum)f, 0, GL_RGBA, 4, 4, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, face);
    glTexParameteri(GL_TEXTURE_CUBE_MAP_EXT, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP_EXT, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP_EXT, GL_TEXTURE_WRAP_S, (GLint)wrap);
    glTexParameteri(GL_TEXTURE_CUBE_MAP_EXT, GL_TEXTURE_WRAP_T, (GLint)wrap);
    glEnable(GL_TEXTURE_CUBE_MAP_EXT);
    const double r[3] = { 0.875, 0.0, 1.0 };
    ct_quad_dir(8, 8, 56, 56, r);
    check_gl_error(GL_NO_ERROR);
    struct ct_expect *e = ct_expect_new();
    unsigned char c[4];
    ct_double_to_rgba((const double[4]){ expect, expect, expect, 1.0 }, c);
    ct_expect_rect(e, 8, 8, 56, 56, c);
    ct_compare(e, 2, 48 * 48, label);
}

CT_TEST(apply, wrap_clamp_to_edge_on_face, CT_RENDER, SEC_APPLY " (OpenGL 1.3, 3.8.6)", WRAP_QUOTE)
{
    wrap_probe(GL_CLAMP_TO_EDGE, 0.0, "clamp_to_edge");
}

CT_TEST(apply, wrap_repeat_on_face, CT_FINDING, SEC_APPLY " (OpenGL 1.3, 3.8.6)", WRAP_QUOTE)
{
    wrap_probe(GL_REPEAT, 0.25, "repeat");
}

CT_SECTION(apply,
    CT_REF(apply, selects_positive_x), CT_REF(apply, selects_negative_x),
    CT_REF(apply, selects_positive_y), CT_REF(apply, selects_negative_y),
    CT_REF(apply, selects_positive_z), CT_REF(apply, selects_negative_z),
    CT_REF(apply, orientation_positive_x), CT_REF(apply, orientation_negative_x),
    CT_REF(apply, orientation_positive_y), CT_REF(apply, orientation_negative_y),
    CT_REF(apply, orientation_positive_z), CT_REF(apply, orientation_negative_z),
    CT_REF(apply, per_fragment_selection_across_faces),
    CT_REF(apply, ties_between_major_axes),
    CT_REF(apply, zero_direction_does_not_stop_the_gl),
    CT_REF(apply, texture_matrix_rotates_direction),
    CT_REF(apply, texture_matrix_nonuniform_scale),
    CT_REF(apply, positive_q_ignored),
    CT_REF(apply, negative_q_ignored),
    CT_REF(apply, texture_matrix_negative_q),
    CT_REF(apply, texture_matrix_zero_q),
    CT_REF(apply, cube_over_1d_every_unit),
    CT_REF(apply, cube_over_2d_every_unit),
    CT_REF(apply, cube_over_3d_every_unit),
    CT_REF(apply, cube_over_all_every_unit),
    CT_REF(apply, disabled_cube_leaves_2d_every_unit),
    CT_REF(apply, incomplete_cube_beside_2d_disables_every_unit),
    CT_REF(apply, modulate_with_primary_colour),
    CT_REF(apply, wrap_clamp_to_edge_on_face),
    CT_REF(apply, wrap_repeat_on_face));
