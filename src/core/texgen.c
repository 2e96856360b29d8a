/* SPDX-License-Identifier: MIT */
/** \file texgen.c — eye-space normal transform and the five texgen modes (GL 1.3 2.10.3-2.10.4, EXT_texture_cube_map 2.10.4). */
#include "cs_texgen.h"
#include "cs_matrix.h"
#include "core_util.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdbool.h>
#include <string.h>

/* fmax(x, y) of two magnitudes, inline (libm's fmax is a call): a NaN argument gives the
 * other one, as fmax does. */
static inline double max_mag(double x, double y)
{
    return (x > y || y != y) ? x : y;
}

static inline double big3(const double v[3])
{
    return max_mag(fabs(v[0]), max_mag(fabs(v[1]), fabs(v[2])));
}

/* |v| without overflow or underflow in the squares: the largest magnitude is factored out. */
static inline double norm3(const double v[3])
{
    double big = big3(v);
    if (!(big > 0) || isinf(big))
        return big;                                   /* 0, Inf, or NaN */
    double a = v[0] / big, b = v[1] / big, c = v[2] / big;
    return big * sqrt(a * a + b * b + c * c);
}

/* v / |v| by the same scaling; returns 0 and leaves out = v when |v| is 0 or not finite. */
static inline int normalize3(const double v[3], double out[3])
{
    double big = big3(v);
    if (!(big > 0) || !isfinite(big)) {
        memmove(out, v, 3 * sizeof v[0]);
        return 0;
    }
    double a = v[0] / big, b = v[1] / big, c = v[2] / big;
    double len = sqrt(a * a + b * b + c * c);
    out[0] = a / len;
    out[1] = b / len;
    out[2] = c / len;
    return 1;
}

/* cs_mat4_transform_d and cs_mat3_transform_d's arithmetic (matrix.c), inline here for the
 * per-vertex paths: the same products summed in the same order. */
static inline void mat4_apply(const double m[16], const double v[4], double out[4])
{
    double r[4];
    for (int i = 0; i < 4; i++)
        r[i] = m[i] * v[0] + m[4 + i] * v[1] + m[8 + i] * v[2] + m[12 + i] * v[3];
    memcpy(out, r, sizeof r);
}

static inline void mat3_apply(const double m[9], const double v[3], double out[3])
{
    double r[3];
    for (int i = 0; i < 3; i++)
        r[i] = m[i] * v[0] + m[3 + i] * v[1] + m[6 + i] * v[2];
    memcpy(out, r, sizeof r);
}

void cs_normal_xform_init_d(struct cs_normal_xform *x, const double modelview[16],
                            int rescale_normal, int normalize)
{
    double mu[9];
    cs_mat3_from_mat4_d(modelview, mu);
    x->invertible = cs_mat3_inverse_transpose_d(mu, x->m);
    x->normalize = normalize != 0;
    x->rescale = 1.0;
    if (rescale_normal) {
        /* Row 3 of Mu^-1 is column 3 of its transpose, x->m[6..8]. */
        double f = 1.0 / norm3(&x->m[6]);   /* a zero, tiny or non-finite row: f = 1 */
        if (f > 0 && isfinite(f))
            x->rescale = f;
    }
}

static inline void normal_to_eye(const struct cs_normal_xform *x, const double n[3], double out[3])
{
    double e[3];
    mat3_apply(x->m, n, e);
    for (int i = 0; i < 3; i++)
        e[i] *= x->rescale;
    if (x->normalize)
        normalize3(e, e);
    memcpy(out, e, sizeof e);
}

void cs_normal_to_eye_d(const struct cs_normal_xform *x, const double n[3], double out[3])
{
    normal_to_eye(x, n, out);
}

static inline void eye_unit_vector(const double eye[4], double u[3])
{
    static const double toward_view[3] = { 0, 0, -1 };
    double v[3] = { eye[0], eye[1], eye[2] };
    if (eye[3] < 0)
        for (int i = 0; i < 3; i++)
            v[i] = -v[i];
    if (!normalize3(v, u) && norm3(v) == 0)
        memcpy(u, toward_view, sizeof toward_view);
}

void cs_eye_unit_vector_d(const double eye[4], double u[3])
{
    eye_unit_vector(eye, u);
}

static inline void texgen_reflection(const double u[3], const double n[3], double r[3])
{
    double nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
    double out[3];
    for (int i = 0; i < 3; i++)
        out[i] = u[i] - 2.0 * n[i] * nu;
    memcpy(r, out, sizeof out);
}

void cs_texgen_reflection_d(const double u[3], const double n[3], double r[3])
{
    texgen_reflection(u, n, r);
}

void cs_texgen_sphere_map_d(const double r[3], double *s, double *t)
{
    double w[3] = { r[0], r[1], r[2] + 1.0 };
    double m = 2.0 * norm3(w);
    if (m == 0) {             /* r = (0, 0, -1): a rim point (cs_texgen.h) */
        *s = 1.0;
        *t = 0.5;
        return;
    }
    *s = r[0] / m + 0.5;
    *t = r[1] / m + 0.5;
}

double cs_texgen_plane_d(const double plane[4], const double v[4])
{
    return plane[0] * v[0] + plane[1] * v[1] + plane[2] * v[2] + plane[3] * v[3];
}

int cs_texgen_eye_plane_d(const double p[4], const double modelview[16], double out[4])
{
    double inv[16];
    int ok = cs_mat4_inverse_d(modelview, inv);
    cs_row4_mul_mat4_d(p, inv, out);
    return ok;
}

/* The per-vertex vectors a unit needs, computed at most once per vertex. */
struct texgen_cache {
    int have_r;
    double r[3];
    int have_sphere;
    double sphere[2];
};

static const double *reflection(struct texgen_cache *c, const struct cs_texgen_vertex *v)
{
    if (!c->have_r) {
        double u[3];
        eye_unit_vector(v->eye, u);
        texgen_reflection(u, v->normal, c->r);
        c->have_r = 1;
    }
    return c->r;
}

static double generate(const struct cs_texgen_unit *unit, int coord,
                       const struct cs_texgen_vertex *v, struct texgen_cache *c, double current)
{
    switch (unit->mode[coord]) {
    case GL_OBJECT_LINEAR:
        return cs_texgen_plane_d(unit->object_plane[coord], v->obj);
    case GL_EYE_LINEAR:
        return cs_texgen_plane_d(unit->eye_plane[coord], v->eye);
    case GL_SPHERE_MAP:
        if (coord > 1)
            return current;
        if (!c->have_sphere) {
            cs_texgen_sphere_map_d(reflection(c, v), &c->sphere[0], &c->sphere[1]);
            c->have_sphere = 1;
        }
        return c->sphere[coord];
    case GL_REFLECTION_MAP:
        return coord < 3 ? reflection(c, v)[coord] : current;
    case GL_NORMAL_MAP:
        return coord < 3 ? v->normal[coord] : current;
    default:
        return current;
    }
}

static inline void texgen_apply(const struct cs_texgen_unit *unit, const struct cs_texgen_vertex *v,
                                const double current[4], double out[4])
{
    struct texgen_cache cache = { 0 };
    double r[4];
    for (int c = 0; c < 4; c++)
        r[c] = (unit->enabled >> c & 1u) ? generate(unit, c, v, &cache, current[c]) : current[c];
    memcpy(out, r, sizeof r);
}

void cs_texgen_apply_d(const struct cs_texgen_unit *unit, const struct cs_texgen_vertex *v,
                       const double current[4], double out[4])
{
    texgen_apply(unit, v, current, out);
}

/* ------------------------------------------------------------------------------------------ */
/* Many vertices */

enum { FROM_CURRENT, FROM_REFLECTION, FROM_NORMAL, FROM_ANY };

/* Where coordinate c of every vertex comes from, and which inputs it needs (1: eye, 2: nf). */
static int coord_source(const struct cs_texgen_unit *unit, int c, unsigned *needs)
{
    if (!(unit->enabled >> c & 1u))
        return FROM_CURRENT;
    switch (unit->mode[c]) {
    case GL_OBJECT_LINEAR: return FROM_ANY;
    case GL_EYE_LINEAR: *needs |= 1u; return FROM_ANY;
    case GL_SPHERE_MAP: *needs |= 3u; return FROM_ANY;
    case GL_REFLECTION_MAP: *needs |= 3u; return c < 3 ? FROM_REFLECTION : FROM_CURRENT;
    case GL_NORMAL_MAP: *needs |= 2u; return c < 3 ? FROM_NORMAL : FROM_CURRENT;
    default: return FROM_CURRENT;
    }
}

void cs_texgen_batch_f(const struct cs_texgen_unit *unit, const double modelview[16],
                       const struct cs_normal_xform *nx, const double *matrix, const float *obj,
                       const float *normal, const float *current, size_t stride,
                       const unsigned *index, size_t n, float *out, size_t out_stride,
                       unsigned ncomp)
{
    unsigned needs = 0;
    int src[4];
    bool any = false, refl = false;
    for (int c = 0; c < 4; c++) {
        src[c] = coord_source(unit, c, &needs);
        any |= src[c] == FROM_ANY;
        refl |= src[c] == FROM_REFLECTION;
    }
    for (size_t k = 0; k < n; k++) {
        size_t i = index ? index[k] : k;
        const float *fo = (const float *)((const char *)obj + i * stride);
        const float *fn = (const float *)((const char *)normal + i * stride);
        const float *fc = (const float *)((const char *)current + i * stride);
        struct cs_texgen_vertex v = { .obj = { fo[0], fo[1], fo[2], fo[3] } };
        double cur[4] = { fc[0], fc[1], fc[2], fc[3] }, res[4];
        if (needs & 1u)
            mat4_apply(modelview, v.obj, v.eye);
        if (needs & 2u) {
            const double nn[3] = { fn[0], fn[1], fn[2] };
            normal_to_eye(nx, nn, v.normal);
        }
        if (any) {
            texgen_apply(unit, &v, cur, res);
        } else {
            double r[3] = { 0, 0, 0 };
            if (refl) {
                double u[3];
                eye_unit_vector(v.eye, u);
                texgen_reflection(u, v.normal, r);
            }
            for (int c = 0; c < 3; c++)
                res[c] = src[c] == FROM_REFLECTION ? r[c] : src[c] == FROM_NORMAL ? v.normal[c] : cur[c];
            res[3] = cur[3];              /* Q: never REFLECTION_MAP or NORMAL_MAP */
        }
        if (matrix)
            mat4_apply(matrix, res, res);
        float *fout = (float *)((char *)out + i * out_stride);
        for (unsigned c = 0; c < ncomp && c < 4; c++)
            fout[c] = (float)res[c];
    }
}

/* The modes TEXTURE_GEN_MODE accepts, each with the coordinates it may be given to. */
static const struct {
    unsigned mode;
    unsigned coords;   /* bit c: coordinate S + c allowed */
} gen_modes[] = {
    { GL_OBJECT_LINEAR, 0xF },
    { GL_EYE_LINEAR, 0xF },
    { GL_SPHERE_MAP, 0x3 },       /* "R or Q when pname indicates SPHERE_MAP": INVALID_ENUM */
    { GL_REFLECTION_MAP, 0x7 },   /* "Q ... REFLECTION_MAP_EXT or NORMAL_MAP_EXT": INVALID_ENUM */
    { GL_NORMAL_MAP, 0x7 },
};

unsigned cs_texgen_error(unsigned coord, unsigned pname, unsigned mode, int vector_form)
{
    /* GL 1.3, 2.10.4: "coord must be one of the constants S, T, R, or Q" and "pname must be one
     * of the three symbolic constants TEXTURE_GEN_MODE, OBJECT_PLANE, or EYE_PLANE". */
    if (coord < GL_S || coord > GL_Q)
        return GL_INVALID_ENUM;
    if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE)
        return vector_form ? 0 : GL_INVALID_ENUM;
    if (pname != GL_TEXTURE_GEN_MODE)
        return GL_INVALID_ENUM;
    for (size_t k = 0; k < CS_COUNT(gen_modes); k++)
        if (gen_modes[k].mode == mode)
            return (gen_modes[k].coords >> (coord - GL_S) & 1u) ? 0 : GL_INVALID_ENUM;
    return GL_INVALID_ENUM;
}
