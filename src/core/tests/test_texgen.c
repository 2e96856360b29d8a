/* SPDX-License-Identifier: MIT */
/** \file test_texgen.c — eye-space normals, the five texgen modes and TexGen validation, against values
 * derived by hand in the comments; and finite results for degenerate input.
 *
 * GL 1.3, 2.10.4: "r = u - 2n'^T ( n'u )", "m = 2 sqrt( rx^2 + ry^2 + (rz + 1)^2 )",
 * "s = rx/m + 1/2"; EXT_texture_cube_map 2.10.4: REFLECTION_MAP gives (rx, ry, rz), NORMAL_MAP
 * (nx', ny', nz'), and "Calling TexGen with a <coord> of Q when <pname> indicates
 * REFLECTION_MAP_EXT generates the error INVALID_ENUM."
 */
#include "check.h"
#include "cs_core.h"
#include "rng.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

#define NEAR(a, b) (fabs((a) - (b)) <= 1e-15 * (1 + fabs(b)))

static int near3(const double a[3], double x, double y, double z)
{
    return NEAR(a[0], x) && NEAR(a[1], y) && NEAR(a[2], z);
}

static void scale(double m[16], double x, double y, double z)
{
    cs_mat4_identity_d(m);
    m[0] = x;
    m[5] = y;
    m[10] = z;
}

static void test_normals(void)
{
    struct cs_normal_xform x;
    double m[16], out[3];
    const double nz[3] = { 0, 0, 1 }, nx[3] = { 1, 0, 0 }, n3[3] = { 0, 3, 0 };

    cs_mat4_identity_d(m);
    cs_normal_xform_init_d(&x, m, 0, 0);
    cs_normal_to_eye_d(&x, n3, out);
    CHECK(near3(out, 0, 3, 0), "identity keeps a non-unit normal: %g %g %g", out[0], out[1], out[2]);

    scale(m, 2, 2, 2);                        /* (2I)^-T = I/2: n' = n/2 */
    cs_normal_xform_init_d(&x, m, 0, 0);
    cs_normal_to_eye_d(&x, nz, out);
    CHECK(near3(out, 0, 0, 0.5), "uniform scale 2: %g %g %g", out[0], out[1], out[2]);
    cs_normal_xform_init_d(&x, m, 1, 0);      /* f = 1/|row 3 of Mu^-1| = 1/0.5 = 2 */
    CHECK(x.rescale == 2, "rescale f = %g", x.rescale);
    cs_normal_to_eye_d(&x, nz, out);
    CHECK(near3(out, 0, 0, 1), "RESCALE_NORMAL restores unit length: %g %g %g", out[0], out[1], out[2]);

    scale(m, 1, 1, 2);                        /* non-uniform: rescale uses row 3 only */
    cs_normal_xform_init_d(&x, m, 1, 0);
    cs_normal_to_eye_d(&x, nx, out);
    CHECK(near3(out, 2, 0, 0), "rescale of (1,0,0) under scale(1,1,2): %g %g %g", out[0], out[1], out[2]);
    cs_normal_xform_init_d(&x, m, 0, 1);
    cs_normal_to_eye_d(&x, n3, out);
    CHECK(near3(out, 0, 1, 0), "NORMALIZE: %g %g %g", out[0], out[1], out[2]);

    /* 90 degrees about z: a rotation's inverse transpose is itself: (1,0,0) -> (0,1,0). */
    double rz[16] = { 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    cs_normal_xform_init_d(&x, rz, 0, 0);
    cs_normal_to_eye_d(&x, nx, out);
    CHECK(near3(out, 0, 1, 0), "rotated normal: %g %g %g", out[0], out[1], out[2]);

    /* A zero normal stays zero under NORMALIZE; a singular model-view gives the identity. */
    const double zero[3] = { 0, 0, 0 };
    cs_normal_xform_init_d(&x, m, 1, 1);
    cs_normal_to_eye_d(&x, zero, out);
    CHECK(out[0] == 0 && out[1] == 0 && out[2] == 0, "zero normal: %g %g %g", out[0], out[1], out[2]);
    scale(m, 1, 1, 0);
    cs_normal_xform_init_d(&x, m, 1, 1);
    CHECK(x.invertible == 0 && x.rescale == 1, "singular: invertible %d f %g", x.invertible, x.rescale);
    cs_normal_to_eye_d(&x, n3, out);
    CHECK(near3(out, 0, 1, 0), "singular model-view, NORMALIZE: %g %g %g", out[0], out[1], out[2]);
}

static void test_eye_vector(void)
{
    static const struct {
        double eye[4], u[3];
        const char *what;
    } cases[] = {
        { { 0, 0, -5, 1 }, { 0, 0, -1 }, "straight ahead" },
        { { 3, 4, 0, 1 }, { 0.6, 0.8, 0 }, "3-4-5" },
        { { 3, 4, 0, -2 }, { -0.6, -0.8, 0 }, "negative w: the point is -(3,4,0)/2" },
        { { 6, 8, 0, 0 }, { 0.6, 0.8, 0 }, "w = 0: a direction" },
        { { 0, 0, 0, 1 }, { 0, 0, -1 }, "vertex at the eye: the view direction" },
        { { -0.0, 0, 0, 1 }, { 0, 0, -1 }, "at the eye, -0" },
        { { 1e300, 1e300, 0, 1 }, { M_SQRT1_2, M_SQRT1_2, 0 }, "huge: no overflow" },
        { { 1e-320, 0, 0, 1 }, { 1, 0, 0 }, "denormal: no underflow" },
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        double u[3];
        cs_eye_unit_vector_d(cases[k].eye, u);
        CHECK(near3(u, cases[k].u[0], cases[k].u[1], cases[k].u[2]), "%s: %g %g %g",
              cases[k].what, u[0], u[1], u[2]);
    }
}

static void test_reflection_and_sphere(void)
{
    double r[3], s, t;
    const double ahead[3] = { 0, 0, -1 }, up[3] = { 0, 0, 1 }, slant[3] = { 0.6, 0, -0.8 };
    cs_texgen_reflection_d(ahead, up, r);       /* n.u = -1: r = u + 2n = (0,0,1) */
    CHECK(near3(r, 0, 0, 1), "head-on: %g %g %g", r[0], r[1], r[2]);
    cs_texgen_reflection_d(slant, up, r);       /* n.u = -0.8: r = (0.6, 0, -0.8 + 1.6) */
    CHECK(near3(r, 0.6, 0, 0.8), "slant: %g %g %g", r[0], r[1], r[2]);
    const double up2[3] = { 0, 0, 2 };          /* not normalized: n.u = -1.6, r_z = -0.8 + 6.4 */
    cs_texgen_reflection_d(slant, up2, r);
    CHECK(near3(r, 0.6, 0, 5.6), "non-unit normal used as is: %g %g %g", r[0], r[1], r[2]);
    const double zero[3] = { 0, 0, 0 };
    cs_texgen_reflection_d(slant, zero, r);     /* zero normal: r = u */
    CHECK(near3(r, 0.6, 0, -0.8), "zero normal: %g %g %g", r[0], r[1], r[2]);

    cs_texgen_sphere_map_d(up, &s, &t);         /* m = 2 sqrt(4) = 4: centre */
    CHECK(s == 0.5 && t == 0.5, "sphere (0,0,1): %g %g", s, t);
    const double ex[3] = { 1, 0, 0 };           /* m = 2 sqrt(2): s = 1/(2 sqrt 2) + 1/2 */
    cs_texgen_sphere_map_d(ex, &s, &t);
    CHECK(NEAR(s, 0.5 + 1 / (2 * sqrt(2.0))) && t == 0.5, "sphere (1,0,0): %.17g %g", s, t);
    const double rr[3] = { 0.6, 0, 0.8 };       /* m = 2 sqrt(0.36 + 3.24) */
    cs_texgen_sphere_map_d(rr, &s, &t);
    CHECK(NEAR(s, 0.6 / (2 * sqrt(3.6)) + 0.5) && t == 0.5, "sphere (.6,0,.8): %.17g", s);
    cs_texgen_sphere_map_d(ahead, &s, &t);      /* m = 0: defined as the rim point (1, 1/2) */
    CHECK(s == 1 && t == 0.5, "sphere (0,0,-1): %g %g", s, t);
    const double huge[3] = { 1e200, 0, 0 };     /* m ~ 2e200, no overflow: s = 1 */
    cs_texgen_sphere_map_d(huge, &s, &t);
    CHECK(s == 1 && t == 0.5, "sphere huge: %g %g", s, t);
}

static void test_planes(void)
{
    const double p[4] = { 1, 2, 3, 4 }, v[4] = { 1, 1, 1, 1 };
    CHECK(cs_texgen_plane_d(p, v) == 10, "plane . v");
    /* Model-view translate(0, 0, -5): M^-1 = translate(0, 0, 5), and (0,0,1,0) M^-1 is row 2
     * of M^-1 = (0, 0, 1, 5).  Check: object origin, eye z = -5: g = -5 + 5 = 0 = p . origin. */
    double mv[16], out[4];
    cs_mat4_identity_d(mv);
    mv[14] = -5;
    const double pz[4] = { 0, 0, 1, 0 };
    CHECK_INT(cs_texgen_eye_plane_d(pz, mv, out), 1);
    CHECK(out[0] == 0 && out[1] == 0 && out[2] == 1 && out[3] == 5, "eye plane %g %g %g %g",
          out[0], out[1], out[2], out[3]);
    double sing[16] = { 0 };
    CHECK_INT(cs_texgen_eye_plane_d(p, sing, out), 0);
    CHECK(out[0] == 1 && out[1] == 2 && out[2] == 3 && out[3] == 4, "singular: p' = p");
}

static void test_apply(void)
{
    struct cs_texgen_unit u;
    memset(&u, 0, sizeof u);
    u.enabled = 0x7;                              /* S, T, R; Q from current */
    u.mode[0] = GL_OBJECT_LINEAR;
    u.mode[1] = GL_EYE_LINEAR;
    u.mode[2] = GL_REFLECTION_MAP;
    u.mode[3] = GL_NORMAL_MAP;                    /* disabled: ignored */
    u.object_plane[0][0] = 1;                     /* s = xo */
    u.eye_plane[1][1] = 1;                        /* t = ye */
    struct cs_texgen_vertex v = { { 2, 3, 4, 1 }, { 5, 6, -10, 1 }, { 0, 0, 1 } };
    const double cur[4] = { 0.1, 0.2, 0.3, 0.4 };
    double out[4];
    cs_texgen_apply_d(&u, &v, cur, out);
    /* r: u = (5,6,-10)/sqrt(161), n.u = -10/sqrt(161), r_z = -10/sqrt(161) + 20/sqrt(161). */
    CHECK(out[0] == 2 && out[1] == 6 && NEAR(out[2], 10 / sqrt(161.0)) && out[3] == 0.4,
          "apply: %g %g %.17g %g", out[0], out[1], out[2], out[3]);

    u.mode[0] = u.mode[1] = GL_SPHERE_MAP;        /* s, t from r; r = n_z */
    u.mode[2] = GL_NORMAL_MAP;
    struct cs_texgen_vertex w = { { 0, 0, 0, 1 }, { 0, 0, -5, 1 }, { 0, 0, 1 } };
    cs_texgen_apply_d(&u, &w, cur, out);          /* r = (0,0,1): sphere centre */
    CHECK(out[0] == 0.5 && out[1] == 0.5 && out[2] == 1 && out[3] == 0.4, "sphere+normal: %g %g %g %g",
          out[0], out[1], out[2], out[3]);

    u.enabled = 0xF;                              /* invalid combinations keep current */
    u.mode[2] = GL_SPHERE_MAP;
    u.mode[3] = GL_REFLECTION_MAP;
    cs_texgen_apply_d(&u, &w, cur, out);
    CHECK(out[2] == 0.3 && out[3] == 0.4, "R sphere / Q reflection keep current: %g %g", out[2], out[3]);
    u.enabled = 0;
    cs_texgen_apply_d(&u, &w, cur, out);
    CHECK(memcmp(out, cur, sizeof cur) == 0, "all disabled: current");
}

/* Finite inputs in float range give finite outputs, whatever the model-view. */
static void test_finite(void)
{
    struct rng r = { 99 };
    static const unsigned modes[] = { GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP,
                                      GL_REFLECTION_MAP, GL_NORMAL_MAP };
    int bad = 0;
    for (int iter = 0; iter < 100000; iter++) {
        double mv[16];
        for (int k = 0; k < 16; k++)
            mv[k] = rng_below(&r, 4) ? ldexp(rng_unit(&r) - 0.5, rng_below(&r, 40) - 20) : 0;
        struct cs_normal_xform x;
        cs_normal_xform_init_d(&x, mv, rng_below(&r, 2), rng_below(&r, 2));
        struct cs_texgen_unit u;
        memset(&u, 0, sizeof u);
        u.enabled = 0xF;
        for (int c = 0; c < 4; c++) {
            u.mode[c] = modes[rng_below(&r, c < 2 ? 5 : c < 3 ? 5 : 2)];
            for (int k = 0; k < 4; k++)
                u.object_plane[c][k] = u.eye_plane[c][k] = rng_unit(&r) * 1e6;
        }
        struct cs_texgen_vertex v;
        double n[3];
        for (int k = 0; k < 4; k++)
            v.obj[k] = rng_below(&r, 3) ? ldexp(rng_unit(&r) - 0.5, rng_below(&r, 200) - 100) : 0;
        for (int k = 0; k < 3; k++)
            n[k] = rng_below(&r, 3) ? ldexp(rng_unit(&r) - 0.5, rng_below(&r, 200) - 100) : 0;
        cs_mat4_transform_d(mv, v.obj, v.eye);
        cs_normal_to_eye_d(&x, n, v.normal);
        const double cur[4] = { 0, 0, 0, 1 };
        double out[4];
        cs_texgen_apply_d(&u, &v, cur, out);
        for (int k = 0; k < 4; k++)
            bad += !isfinite(out[k]);
    }
    CHECK_INT(bad, 0);
}

/* cs_texgen_batch_f is the composition of the single-vertex functions, bit for bit: random
 * model-views, texture matrices, modes, vertices (special values included), every stride. */
static float batch_value(struct rng *r)
{
    switch (rng_below(r, 8)) {
    case 0: return 0.0f;
    case 1: return -0.0f;
    case 2: return rng_float_bits(r);                 /* any exponent, Inf, NaN */
    default: return (float)(4 * rng_unit(r) - 2);
    }
}

static void batch_reference(const struct cs_texgen_unit *u, const double mv[16],
                            const struct cs_normal_xform *x, const double *m, const float *v,
                            float out[4])
{
    struct cs_texgen_vertex tv = { .obj = { v[0], v[1], v[2], v[3] } };
    const double n[3] = { v[4], v[5], v[6] };
    const double cur[4] = { v[7], v[8], v[9], v[10] };
    double res[4];
    cs_mat4_transform_d(mv, tv.obj, tv.eye);
    cs_normal_to_eye_d(x, n, tv.normal);
    cs_texgen_apply_d(u, &tv, cur, res);
    if (m)
        cs_mat4_transform_d(m, res, res);
    for (int k = 0; k < 4; k++)
        out[k] = (float)res[k];
}

static void test_batch(void)
{
    struct rng r = { 2024 };
    static const unsigned modes[] = { GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP,
                                      GL_REFLECTION_MAP, GL_NORMAL_MAP };
    enum { N = 64, STRIDE = 12 };                   /* obj 4, normal 3, current 4, pad 1 */
    long diff = 0;
    for (int iter = 0; iter < 4000; iter++) {
        double mv[16], tm[16];
        for (int k = 0; k < 16; k++) {
            mv[k] = rng_below(&r, 4) ? 4 * rng_unit(&r) - 2 : 0;
            tm[k] = rng_below(&r, 3) ? 4 * rng_unit(&r) - 2 : (k % 5 == 0);
        }
        struct cs_normal_xform x;
        cs_normal_xform_init_d(&x, mv, rng_below(&r, 2), rng_below(&r, 2));
        struct cs_texgen_unit u;
        memset(&u, 0, sizeof u);
        u.enabled = (unsigned)rng_below(&r, 16);
        /* Half of the units are all REFLECTION_MAP or all NORMAL_MAP (the fast paths). */
        unsigned one = rng_below(&r, 2) ? modes[3 + rng_below(&r, 2)] : 0;
        for (int c = 0; c < 4; c++) {
            u.mode[c] = one ? one : modes[rng_below(&r, 5)];
            for (int k = 0; k < 4; k++) {
                u.object_plane[c][k] = 4 * rng_unit(&r) - 2;
                u.eye_plane[c][k] = 4 * rng_unit(&r) - 2;
            }
        }
        float in[N * STRIDE], out[N * 4], ref[4];
        for (int k = 0; k < N * STRIDE; k++)
            in[k] = batch_value(&r);
        const double *m = rng_below(&r, 2) ? tm : NULL;
        unsigned ncomp = 3 + (unsigned)rng_below(&r, 2);
        memset(out, 0, sizeof out);
        /* Every vertex, or every third one through an index list (the others untouched). */
        unsigned index[N], ni = 0;
        bool indexed = rng_below(&r, 2);
        for (unsigned i = 0; i < N; i++)
            if (i % 3 == 0)
                index[ni++] = i;
        cs_texgen_batch_f(&u, mv, &x, m, in, in + 4, in + 7, STRIDE * sizeof(float),
                          indexed ? index : NULL, indexed ? ni : N, out, 4 * sizeof(float), ncomp);
        for (int i = 0; i < N; i++) {
            if (indexed && i % 3 != 0) {
                for (int k = 0; k < 4; k++)
                    diff += out[4 * i + k] != 0;
                continue;
            }
            batch_reference(&u, mv, &x, m, in + i * STRIDE, ref);
            for (unsigned k = 0; k < ncomp; k++)
                diff += memcmp(&out[4 * i + k], &ref[k], sizeof ref[k]) != 0 &&
                        !(isnan(out[4 * i + k]) && isnan(ref[k]));
            diff += ncomp < 4 && out[4 * i + 3] != 0;   /* not written */
        }
    }
    CHECK_INT(diff, 0);
}

static void test_validation(void)
{
    /* coord x mode for pname TEXTURE_GEN_MODE: 0 = accepted. */
    static const struct {
        unsigned coord, mode, err;
    } modes[] = {
        { GL_S, GL_OBJECT_LINEAR, 0 }, { GL_Q, GL_OBJECT_LINEAR, 0 }, { GL_Q, GL_EYE_LINEAR, 0 },
        { GL_S, GL_SPHERE_MAP, 0 }, { GL_T, GL_SPHERE_MAP, 0 },
        { GL_R, GL_SPHERE_MAP, GL_INVALID_ENUM }, { GL_Q, GL_SPHERE_MAP, GL_INVALID_ENUM },
        { GL_S, GL_REFLECTION_MAP, 0 }, { GL_R, GL_REFLECTION_MAP, 0 },
        { GL_Q, GL_REFLECTION_MAP, GL_INVALID_ENUM },
        { GL_T, GL_NORMAL_MAP, 0 }, { GL_R, GL_NORMAL_MAP, 0 },
        { GL_Q, GL_NORMAL_MAP, GL_INVALID_ENUM },
        { GL_S, 0, GL_INVALID_ENUM }, { GL_S, GL_TEXTURE_CUBE_MAP, GL_INVALID_ENUM },
        { GL_S, GL_LINEAR, GL_INVALID_ENUM },
        { GL_S - 1, GL_OBJECT_LINEAR, GL_INVALID_ENUM }, { GL_Q + 1, GL_EYE_LINEAR, GL_INVALID_ENUM },
    };
    for (size_t k = 0; k < sizeof modes / sizeof modes[0]; k++) {
        check_gl_error(cs_texgen_error(modes[k].coord, GL_TEXTURE_GEN_MODE, modes[k].mode, 0),
                       modes[k].err);
        check_gl_error(cs_texgen_error(modes[k].coord, GL_TEXTURE_GEN_MODE, modes[k].mode, 1),
                       modes[k].err);
    }
    check_gl_error(cs_texgen_error(GL_S, GL_OBJECT_PLANE, 0, 1), 0);
    check_gl_error(cs_texgen_error(GL_Q, GL_EYE_PLANE, 0, 1), 0);
    check_gl_error(cs_texgen_error(GL_S, GL_OBJECT_PLANE, 0, 0), GL_INVALID_ENUM);
    check_gl_error(cs_texgen_error(GL_T, GL_EYE_PLANE, GL_SPHERE_MAP, 0), GL_INVALID_ENUM);
    check_gl_error(cs_texgen_error(GL_S, GL_TEXTURE_GEN_S, GL_OBJECT_LINEAR, 1), GL_INVALID_ENUM);
    check_gl_error(cs_texgen_error(GL_R + 7, GL_OBJECT_PLANE, 0, 1), GL_INVALID_ENUM);
}

int main(void)
{
    test_normals();
    test_eye_vector();
    test_reflection_and_sphere();
    test_planes();
    test_apply();
    test_finite();
    test_batch();
    test_validation();
    return check_done("test_texgen");
}
