/* SPDX-License-Identifier: MIT */
/** \file clip_split.h — the clip backend's splitter: a triangle's exact partition by cube faces in direction space (pure C, no GL calls).
 *
 * A vertex carries one cube-map direction per emulated unit.  The host interpolates a
 * triangle's attributes linearly in clip space, so the direction at a point of the triangle is
 * d(b) = b0 d0 + b1 d1 + b2 d2 with b the point's (homogeneous) barycentric weights, and every
 * face-boundary function is linear in b.  The face regions of direction space are cut out by
 * six planes through the origin, n.d = 0 with n = e_a +- e_b (a < b), whose half-spaces
 * src/core gives per face (cs_cube_face_halfspaces, with the tie rule as strictness).
 *
 * The splitter builds the arrangement of the planes that cross the triangle (a conforming
 * planar subdivision: each cut splits every cell it crosses, and cells share the vertices they
 * meet at), gives each cell a face per unit from its side of every plane, and merges the cells
 * of one face tuple into one convex piece.  Watertightness across triangles rests on the
 * vertices that lie on the triangle's edges:
 *   - they are computed from the edge's two endpoints only, in a canonical order (by value),
 *     so two triangles sharing an edge compute bit-identical points;
 *   - an edge keeps exactly the points where the face tuple changes along it, decided from
 *     the edge's data only (a plane containing the whole edge counts as either side), so a
 *     neighbour that needs no split (all its vertices strictly inside one face) has none there.
 * Generated vertices are described by recipes (an edge parameter or barycentric weights) that
 * the caller applies to every attribute, so they interpolate exactly as the host would.
 */
#pragma once

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <math.h>
#include <string.h>

#include "cs_cube.h"

#define CLIP_MAX_UNITS 8
#define CLIP_UNIT_PLANES 6
#define CLIP_MAX_PLANES (CLIP_MAX_UNITS * CLIP_UNIT_PLANES)
/** Planes of the view volume a triangle may also be cut by (clip_split_triangle_cut): the
 * host's near and far planes. */
#define CLIP_MAX_CUTS 2

/** A vertex's side of every plane: bit CLIP_UNIT_PLANES*unit + k of pos (neg) is set when
 * plane k of that unit's direction is > 0 (< 0).  Computed exactly (integer comparisons of the
 * IEEE bit patterns), so it is immune to flush-to-zero modes. */
struct clip_vclass {
    uint64_t pos, neg;
};

/* (These three are inline: the layer classifies every distinct vertex of a draw.) */

/** Directions as the splitter uses them: core's sanitizing rule applied (NaN -> +0; Inf ->
 * +-1 with the finite components +-0), in place. */
static inline void clip_sanitize(unsigned nunits, float *dir)
{
    for (unsigned u = 0; u < nunits; u++) {
        const float *d = dir + 3 * u;
        if (!isfinite(d[0]) || !isfinite(d[1]) || !isfinite(d[2]))
            cs_cube_sanitize_f(dir + 3 * u, dir + 3 * u);
    }
}

/* Order-preserving integer key of a float: -0 and +0 both 0. */
static inline int32_t clip_fkey(float x)
{
    int32_t k;
    memcpy(&k, &x, sizeof k);
    return k < 0 ? -(k & 0x7fffffff) : k;
}

/** Sides of a vertex whose directions are dir[3*unit + i] (sanitized). */
static inline void clip_classify(unsigned nunits, const float *dir, struct clip_vclass *c)
{
    uint64_t pos = 0, neg = 0;
    for (unsigned u = 0; u < nunits; u++) {
        const float *d = dir + 3 * u;
        int32_t x = clip_fkey(d[0]), y = clip_fkey(d[1]), z = clip_fkey(d[2]);
        /* Plane p: d[a] + sb d[b] > 0  <=>  d[a] > -sb d[b], compared exactly (integer keys),
         * for planes[] = (x,y,-1) (x,y,+1) (x,z,-1) (x,z,+1) (y,z,-1) (y,z,+1). */
        unsigned pu = 0, nu = 0;
#define CLIP_SIDE(p, l, r)                                                                  \
    (pu |= (unsigned)((l) > (r)) << (p), nu |= (unsigned)((l) < (r)) << (p))
        CLIP_SIDE(0, x, y);
        CLIP_SIDE(1, x, -y);
        CLIP_SIDE(2, x, z);
        CLIP_SIDE(3, x, -z);
        CLIP_SIDE(4, y, z);
        CLIP_SIDE(5, y, -z);
#undef CLIP_SIDE
        pos |= (uint64_t)pu << (CLIP_UNIT_PLANES * u);
        neg |= (uint64_t)nu << (CLIP_UNIT_PLANES * u);
    }
    c->pos = pos;
    c->neg = neg;
}

/* clip_strict_face's table (clip_split.c), by pos | neg << 6 of one unit's six planes. */
extern signed char clip_strict_face_table[1u << (2 * CLIP_UNIT_PLANES)];

/** The face whose region contains the vertex's direction of `unit` strictly (every one of the
 * face's four half-spaces strictly), or -1 when it lies on a face boundary. */
static inline int clip_strict_face(const struct clip_vclass *c, unsigned unit)
{
    unsigned p = (unsigned)(c->pos >> (CLIP_UNIT_PLANES * unit)) & 63u;
    unsigned q = (unsigned)(c->neg >> (CLIP_UNIT_PLANES * unit)) & 63u;
    return clip_strict_face_table[p | q << 6];
}

/** The faces of the interior of a polygon none of whose planes is crossed (no plane has a
 * vertex on each side): from the polygon's side of every plane, ties broken by core's rule.
 * Returns false if some plane is crossed. */
bool clip_uniform_faces(const struct clip_vclass *c, size_t n, unsigned nunits,
                        signed char face[CLIP_MAX_UNITS]);

/** Does a primitive with these vertex classes need splitting?  (Some plane is crossed.) */
static inline bool clip_crossed(const struct clip_vclass *c, size_t n)
{
    uint64_t p = 0, q = 0;
    for (size_t i = 0; i < n; i++) {
        p |= c[i].pos;
        q |= c[i].neg;
    }
    return (p & q) != 0;
}

/* ---- splitting one triangle ---- */

enum clip_vkind { CLIP_V_ORIG, CLIP_V_EDGE, CLIP_V_INNER };

/** How to build a vertex from the triangle's vertices 0, 1, 2; apply it to every attribute. */
struct clip_recipe {
    unsigned char kind;      /* enum clip_vkind */
    unsigned char a, b;      /* ORIG: vertex a; EDGE: a = canonical first endpoint, b = second */
    double u;                /* EDGE: A = A[a] + u (A[b] - A[a]) */
    double w[3];             /* INNER: A = w0 A0 + w1 A1 + w2 A2;  every kind: its weights */
    unsigned char cut;       /* k + 1: a point of cut plane k (clip_split_triangle_cut), else 0 */
};

/** One piece: a convex polygon of ids into clip_split::v, counter-clockwise in the sense of
 * the triangle (the same winding), with a face per unit.  edge[k] is the triangle edge
 * (0: v0-v1, 1: v1-v2, 2: v2-v0) the polygon's edge from vertex k to vertex k+1 lies on, or
 * -1 for an edge inside the triangle. */
struct clip_piece {
    unsigned first, count;   /* into clip_split::poly and ::edge */
    signed char face[CLIP_MAX_UNITS];
};

/** Workspace and result of clip_split_triangle; zero-initialize, reuse, free with
 * clip_split_free.  Memory grows to the largest triangle seen and is then reused. */
struct clip_split {
    /* result */
    struct clip_recipe *v;
    size_t nv;
    unsigned *poly;
    signed char *edge;
    struct clip_piece *piece;
    size_t npiece;
    /* Face tuples whose cells could not be merged into one chain (their union touched itself
     * through rounding, which happens only near a point where a direction vanishes or in
     * extreme magnitude ratios) and were emitted cell by cell: their triangle-edge points
     * where nothing changes stay, so a neighbour may not have them. */
    unsigned fallbacks;
    /* internal */
    struct clip_ws *ws;
};

/** Split the triangle whose vertices have directions dir[k][3*unit + i] (sanitized) into
 * pieces with one face per unit.  Returns the number of pieces (>= 1), or 0 when out of
 * memory.  A triangle no plane crosses gives one piece: the triangle itself. */
size_t clip_split_triangle(struct clip_split *s, unsigned nunits, const float *const dir[3]);

/** The same, and the triangle cut by ncut (<= CLIP_MAX_CUTS) more planes, linear in the
 * weights like the face planes: cut[k][i] is plane k's value at vertex i, > 0 inside; the part
 * where one is < 0 is dropped (the host clips it away: GL 1.3 2.11).  The points where a cut
 * plane crosses the triangle's edges or a face boundary carry recipe field `cut` = k + 1.
 * Returns false when out of memory; s->npiece may then be 0 (nothing inside). */
bool clip_split_triangle_cut(struct clip_split *s, unsigned nunits, const float *const dir[3],
                             unsigned ncut, const double cut[][3]);

/** A vertex of recipe r added to s->v after a split (a corner the caller places inside the
 * triangle); returns its id, or -1 when out of memory. */
int clip_split_add_vertex(struct clip_split *s, const struct clip_recipe *r);

/** Piece `piece`'s polygon with vertex `id` put between its corners `after` and `after` + 1
 * (an edge inside the triangle: both new edges are inside too), then rotated so that corner
 * `apex` of the new polygon comes first (the corner its fan is drawn from).  False when out
 * of memory or the positions are not the polygon's. */
bool clip_split_insert_corner(struct clip_split *s, size_t piece, unsigned after, unsigned id,
                              unsigned apex);

void clip_split_free(struct clip_split *s);

/** For tests: every triangle through the arrangement, none through the one-plane path
 * (clip_split.c: split_one_plane builds the same pieces directly). */
extern bool clip_split_arrangement_only;

/** Apply a recipe to n floats of the three vertices' attribute arrays (inline: a generated
 * vertex applies it to each of its attributes). */
static inline void clip_recipe_apply(const struct clip_recipe *r, const float *const a[3],
                                     size_t n, float *out)
{
    if (r->kind == CLIP_V_ORIG) {
        memcpy(out, a[r->a], n * sizeof *out);
    } else if (r->kind == CLIP_V_EDGE) {
        const float *x = a[r->a], *y = a[r->b];
        for (size_t i = 0; i < n; i++)
            out[i] = (float)((double)x[i] + r->u * ((double)y[i] - (double)x[i]));
    } else {
        for (size_t i = 0; i < n; i++)
            out[i] = (float)(r->w[0] * a[0][i] + r->w[1] * a[1][i] + r->w[2] * a[2][i]);
    }
}

/** The same in double precision (for directions). */
static inline void clip_recipe_apply_d(const struct clip_recipe *r, const float *const a[3],
                                       size_t n, double *out)
{
    if (r->kind == CLIP_V_ORIG) {
        for (size_t i = 0; i < n; i++)
            out[i] = a[r->a][i];
    } else if (r->kind == CLIP_V_EDGE) {
        const float *x = a[r->a], *y = a[r->b];
        for (size_t i = 0; i < n; i++)
            out[i] = (double)x[i] + r->u * ((double)y[i] - (double)x[i]);
    } else {
        for (size_t i = 0; i < n; i++)
            out[i] = r->w[0] * a[0][i] + r->w[1] * a[1][i] + r->w[2] * a[2][i];
    }
}

/** Split a segment: the parameters 0 < u_1 < ... < u_m < 1 where the face tuple changes along
 * d0 -> d1 (canonical order inside, so the result does not depend on the order given, up to
 * u -> 1 - u).  Returns m (<= CLIP_MAX_PLANES); faces[k] (k = 0..m) is the tuple of the k-th
 * sub-segment, nunits entries each. */
size_t clip_split_segment(unsigned nunits, const float *d0, const float *d1,
                          double u[CLIP_MAX_PLANES],
                          signed char faces[][CLIP_MAX_UNITS]);
