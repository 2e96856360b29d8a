/* SPDX-License-Identifier: MIT */
/** \file clip_split.c — the face partition of a triangle (or a segment) in direction space; see clip_split.h. */
#include "clip_split.h"

#include "cs_core.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------------------------------ */
/* The six planes, and each face's four half-spaces in their terms, read from src/core. */

struct plane {
    unsigned char a, b;      /* f = d[a] + sb * d[b], a < b */
    signed char sb;
};
struct face_hs {
    unsigned char plane;
    signed char orient;      /* the half-space is orient * f > 0 (strict) or >= 0 */
    bool strict;
};

/* Plane p: pair p / 2 of (x,y), (x,z), (y,z), sb = -1 for even p, +1 for odd (plane_index). */
static const struct plane planes[CLIP_UNIT_PLANES] = {
    { 0, 1, -1 }, { 0, 1, 1 }, { 0, 2, -1 }, { 0, 2, 1 }, { 1, 2, -1 }, { 1, 2, 1 },
};
static struct face_hs face_hs[CS_FACE_COUNT][4];
static unsigned need_pos[CS_FACE_COUNT], need_neg[CS_FACE_COUNT];   /* strict containment */
/* clip_strict_face by table: index pos | neg << 6 of one unit's six planes. */
signed char clip_strict_face_table[1u << (2 * CLIP_UNIT_PLANES)];
/* face_from_signs by table, with the same index. */
static signed char signs_face[1u << (2 * CLIP_UNIT_PLANES)];
static int face_from_signs(const signed char s[CLIP_UNIT_PLANES]);

/* Plane index of n = e_a +- e_b: pairs (x,y), (x,z), (y,z), each with sb = -1 then +1. */
static int plane_index(int lo, int hi, int sb)
{
    int pair = lo == 0 ? hi - 1 : 2;
    return 2 * pair + (sb > 0);
}

__attribute__((constructor)) static void clip_split_tables(void)
{
    for (int f = 0; f < CS_FACE_COUNT; f++) {
        struct cs_halfspace hs[4];
        cs_cube_face_halfspaces(f, hs);
        for (int k = 0; k < 4; k++) {
            int ax[2], n = 0;
            for (int i = 0; i < 3; i++)
                if (hs[k].n[i] != 0)
                    ax[n++] = i;
            /* n.d = orient * (d[lo] + sb d[hi]) with orient = n[lo], sb = n[hi] / n[lo]. */
            int orient = hs[k].n[ax[0]] > 0 ? 1 : -1;
            int sb = (hs[k].n[ax[1]] > 0 ? 1 : -1) * orient;
            struct face_hs *h = &face_hs[f][k];
            h->plane = (unsigned char)plane_index(ax[0], ax[1], sb);
            h->orient = (signed char)orient;
            h->strict = hs[k].strict != 0;
            if (orient > 0)
                need_pos[f] |= 1u << h->plane;
            else
                need_neg[f] |= 1u << h->plane;
        }
    }
    for (unsigned k = 0; k < sizeof clip_strict_face_table; k++) {
        unsigned p = k & 63u, q = k >> 6;
        signed char sg[CLIP_UNIT_PLANES];
        for (int i = 0; i < CLIP_UNIT_PLANES; i++)
            sg[i] = (signed char)((p >> i & 1u) ? 1 : (q >> i & 1u) ? -1 : 0);
        signs_face[k] = (signed char)(p & q ? -1 : face_from_signs(sg));
        clip_strict_face_table[k] = -1;
        for (int f = 0; f < CS_FACE_COUNT; f++)
            if ((p & need_pos[f]) == need_pos[f] && (q & need_neg[f]) == need_neg[f]) {
                clip_strict_face_table[k] = (signed char)f;
                break;
            }
    }
}

/* (clip_sanitize, clip_classify, clip_strict_face: inline, in clip_split.h) */

/* The first face whose half-spaces contain a point with these signs of the six planes, or -1
 * (the zero vector, or signs no direction has).  Strictness carries core's tie rule. */
static int face_from_signs(const signed char s[CLIP_UNIT_PLANES])
{
    int zero = 1;
    for (int p = 0; p < CLIP_UNIT_PLANES; p++)
        zero &= s[p] == 0;
    if (zero)
        return -1;
    for (int f = 0; f < CS_FACE_COUNT; f++) {
        int ok = 1;
        for (int k = 0; k < 4 && ok; k++) {
            int v = face_hs[f][k].orient * s[face_hs[f][k].plane];
            ok = v > 0 || (v == 0 && !face_hs[f][k].strict);
        }
        if (ok)
            return f;
    }
    return -1;
}

/* face_from_signs(s), by table. */
static inline int face_of_signs(const signed char s[CLIP_UNIT_PLANES])
{
    unsigned p = 0, q = 0;
    for (int i = 0; i < CLIP_UNIT_PLANES; i++) {
        p |= (unsigned)(s[i] > 0) << i;
        q |= (unsigned)(s[i] < 0) << i;
    }
    return signs_face[p | q << CLIP_UNIT_PLANES];
}

/* face_from_signs of unit u's signs in these class bits (no plane in both). */
static inline int face_of_bits(uint64_t pos, uint64_t neg, unsigned u)
{
    unsigned p = (unsigned)(pos >> (CLIP_UNIT_PLANES * u)) & 63u;
    unsigned q = (unsigned)(neg >> (CLIP_UNIT_PLANES * u)) & 63u;
    return signs_face[p | q << CLIP_UNIT_PLANES];
}

static signed char sign_of(uint64_t pos, uint64_t neg, unsigned p)
{
    return (pos >> p) & 1 ? 1 : (neg >> p) & 1 ? -1 : 0;
}

bool clip_uniform_faces(const struct clip_vclass *c, size_t n, unsigned nunits,
                        signed char face[CLIP_MAX_UNITS])
{
    uint64_t pos = 0, neg = 0;
    for (size_t i = 0; i < n; i++) {
        pos |= c[i].pos;
        neg |= c[i].neg;
    }
    if (pos & neg)
        return false;
    for (unsigned u = 0; u < nunits; u++)
        face[u] = (signed char)face_of_bits(pos, neg, u);
    return true;
}

static double plane_value(const float *dir, unsigned p)
{
    const float *d = dir + 3 * (p / CLIP_UNIT_PLANES);
    const struct plane *pl = &planes[p % CLIP_UNIT_PLANES];
    return (double)d[pl->a] + pl->sb * (double)d[pl->b];
}

/* Canonical order of two vertices by value: their direction tuples' bit patterns. */
static int dir_compare(const float *x, const float *y, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        uint32_t a, b;
        memcpy(&a, &x[i], sizeof a);
        memcpy(&b, &y[i], sizeof b);
        if (a != b)
            return a < b ? -1 : 1;
    }
    return 0;
}

/* ------------------------------------------------------------------------------------------ */
/* Recipes */

/* (clip_recipe_apply, clip_recipe_apply_d: inline, in clip_split.h) */

/* ------------------------------------------------------------------------------------------ */
/* The workspace */

/* The planes of one triangle: its units' (6 each), then the cut planes. */
#define SPLIT_PLANES (CLIP_MAX_PLANES + CLIP_MAX_CUTS)
_Static_assert(SPLIT_PLANES <= 64, "a vertex's sides are 64-bit masks");

struct cell {
    unsigned first, n;
    signed char side[SPLIT_PLANES];   /* per active plane */
    uint32_t tuple;                      /* faces, 3 bits each (face + 1) */
};

struct memo {
    unsigned a, b, id;
};

struct hedge {
    unsigned a, b, next;
    signed char edge;
    bool used;
};

struct clip_ws {
    /* the triangle */
    unsigned nunits, nplanes, m;         /* units, planes (6 per unit), active planes */
    unsigned nall;                       /* nplanes and the cut planes after them */
    unsigned act[SPLIT_PLANES];       /* active plane numbers */
    double f[3][SPLIT_PLANES];        /* plane values at the vertices */
    struct clip_vclass cls[3];
    const float *dir[3];
    /* per vertex: sign and value per active plane, the edge it lies on, kept */
    signed char *sg;
    double *val;
    signed char *vedge;
    bool *kept;
    size_t cap_v;
    int edgevert[3][SPLIT_PLANES];    /* vertex of active plane j on edge e, or -1 */
    /* cells, double-buffered */
    struct cell *cell[2];
    size_t ncell[2], cap_cell[2];
    unsigned *cv[2];
    signed char *ce[2];
    size_t ncv[2], cap_cv[2], cap_ce[2];
    struct memo *memo;
    size_t nmemo, cap_memo;
    struct hedge *he;
    size_t nhe, cap_he;
    size_t cap_poly, cap_piece, npoly;
};

static bool grow(void **p, size_t *cap, size_t need, size_t elem)
{
    if (need <= *cap)
        return true;
    size_t n = *cap ? *cap : 16;
    while (n < need)
        n *= 2;
    void *q = realloc(*p, n * elem);
    if (!q)
        return false;
    *p = q;
    *cap = n;
    return true;
}

#define GROW(ptr, cap, need) grow((void **)&(ptr), &(cap), (need), sizeof *(ptr))

void clip_split_free(struct clip_split *s)
{
    struct clip_ws *w = s->ws;
    if (w) {
        free(w->sg);
        free(w->val);
        free(w->vedge);
        free(w->kept);
        for (int i = 0; i < 2; i++) {
            free(w->cell[i]);
            free(w->cv[i]);
            free(w->ce[i]);
        }
        free(w->memo);
        free(w->he);
        free(w);
    }
    free(s->v);
    free(s->poly);
    free(s->edge);
    free(s->piece);
    memset(s, 0, sizeof *s);
}

static bool grow_vertices(struct clip_split *s, size_t need);

static inline bool reserve_vertices(struct clip_split *s, size_t need)
{
    return need <= s->ws->cap_v || grow_vertices(s, need);
}

static bool grow_vertices(struct clip_split *s, size_t need)
{
    struct clip_ws *w = s->ws;
    size_t n = w->cap_v ? w->cap_v * 2 : 32;
    while (n < need)
        n *= 2;
    void *p;
    if (!(p = realloc(s->v, n * sizeof *s->v)))
        return false;
    s->v = p;
    if (!(p = realloc(w->sg, n * SPLIT_PLANES)))
        return false;
    w->sg = p;
    if (!(p = realloc(w->val, n * SPLIT_PLANES * sizeof(double))))
        return false;
    w->val = p;
    if (!(p = realloc(w->vedge, n)))
        return false;
    w->vedge = p;
    if (!(p = realloc(w->kept, n * sizeof(bool))))
        return false;
    w->kept = p;
    w->cap_v = n;
    return true;
}

/* A new vertex with its recipe; returns its id or -1 when out of memory. */
static int new_vertex(struct clip_split *s, const struct clip_recipe *r, int edge)
{
    struct clip_ws *w = s->ws;
    size_t id = s->nv;
    if (!reserve_vertices(s, id + 1))
        return -1;
    s->v[id] = *r;
    w->vedge[id] = (signed char)edge;
    w->kept[id] = true;
    s->nv = id + 1;
    return (int)id;
}

static signed char *vsg(struct clip_ws *w, size_t id) { return w->sg + id * SPLIT_PLANES; }
static double *vval(struct clip_ws *w, size_t id) { return w->val + id * SPLIT_PLANES; }

/* ------------------------------------------------------------------------------------------ */
/* Points on the triangle's edges */

struct edge_data {
    int lo, hi;
    signed char slo[SPLIT_PLANES], shi[SPLIT_PLANES];
    double cu[SPLIT_PLANES];          /* crossing parameter, or -1 */
};

/* Sign of plane p on the edge just before (after > 0: just after) parameter u. */
static signed char edge_sign(const struct edge_data *ed, unsigned p, double u, int after)
{
    if (ed->cu[p] < 0)
        return ed->slo[p] ? ed->slo[p] : ed->shi[p];
    double c = ed->cu[p];
    bool past = after ? c <= u : c < u;
    return past ? ed->shi[p] : ed->slo[p];
}

/* Does the face of `unit` change at parameter u along the edge, for either side of every
 * plane that contains the whole edge?  Decided from the edge's data only, so both triangles
 * of a shared edge agree. */
static bool edge_face_changes(const struct edge_data *ed, unsigned unit, double u)
{
    signed char before[CLIP_UNIT_PLANES], after[CLIP_UNIT_PLANES];
    int zero[CLIP_UNIT_PLANES], nz = 0;
    for (int k = 0; k < CLIP_UNIT_PLANES; k++) {
        unsigned p = CLIP_UNIT_PLANES * unit + (unsigned)k;
        before[k] = edge_sign(ed, p, u, 0);
        after[k] = edge_sign(ed, p, u, 1);
        if (before[k] == 0 && after[k] == 0)
            zero[nz++] = k;
    }
    for (unsigned mask = 0; mask < (1u << nz); mask++) {
        for (int i = 0; i < nz; i++)
            before[zero[i]] = after[zero[i]] = (mask >> i) & 1 ? 1 : -1;
        if (face_of_signs(before) != face_of_signs(after))
            return true;
    }
    return false;
}

/* Edge e's ends in canonical order (by value: both triangles of a shared edge agree); returns
 * their comparison, 0 when the two directions are the same. */
static int canonical_ends(const struct clip_ws *w, int e, int *lo, int *hi)
{
    int i = e, j = (e + 1) % 3;
    int c = dir_compare(w->dir[i], w->dir[j], 3 * (size_t)w->nunits);
    *lo = c <= 0 ? i : j;
    *hi = c <= 0 ? j : i;
    return c;
}

/* Where plane p, of opposite strict signs at the ends, crosses the edge lo -> hi. */
static double crossing_u(const struct clip_ws *w, int lo, int hi, unsigned p)
{
    double a = w->f[lo][p], b = w->f[hi][p];
    double u = a / (a - b);
    return u < 0 ? 0 : u > 1 ? 1 : u;
}

static void edge_setup(const struct clip_ws *w, int e, struct edge_data *ed)
{
    int c = canonical_ends(w, e, &ed->lo, &ed->hi);
    for (unsigned p = 0; p < w->nall; p++) {
        ed->slo[p] = sign_of(w->cls[ed->lo].pos, w->cls[ed->lo].neg, p);
        ed->shi[p] = sign_of(w->cls[ed->hi].pos, w->cls[ed->hi].neg, p);
        ed->cu[p] = c != 0 && ed->slo[p] * ed->shi[p] < 0 ? crossing_u(w, ed->lo, ed->hi, p) : -1;
    }
}

/* Create the vertices where active planes cross edge e: one per distinct parameter, with
 * signs from the order of the crossings along the edge. */
static bool add_edge_vertices(struct clip_split *s, int e)
{
    struct clip_ws *w = s->ws;
    struct edge_data ed;
    edge_setup(w, e, &ed);
    unsigned order[SPLIT_PLANES], n = 0;
    for (unsigned j = 0; j < w->m; j++) {
        w->edgevert[e][j] = -1;
        if (ed.cu[w->act[j]] < 0)
            continue;
        unsigned k = n++;                 /* insertion sort by parameter */
        while (k > 0 && ed.cu[w->act[order[k - 1]]] > ed.cu[w->act[j]]) {
            order[k] = order[k - 1];
            k--;
        }
        order[k] = j;
    }
    for (unsigned g = 0; g < n;) {
        double u = ed.cu[w->act[order[g]]];
        struct clip_recipe r = { .kind = CLIP_V_EDGE, .a = (unsigned char)ed.lo,
                                 .b = (unsigned char)ed.hi, .u = u };
        r.w[ed.lo] = 1 - u;
        r.w[ed.hi] = u;
        int id = new_vertex(s, &r, e);
        if (id < 0)
            return false;
        bool cut = false;
        for (; g < n && ed.cu[w->act[order[g]]] == u; g++) {
            w->edgevert[e][order[g]] = id;
            if (w->act[order[g]] >= w->nplanes) {
                cut = true;
                s->v[id].cut = (unsigned char)(w->act[order[g]] - w->nplanes + 1);
            }
        }
        signed char *sg = vsg(w, (size_t)id);
        double *val = vval(w, (size_t)id);
        for (unsigned j = 0; j < w->m; j++) {
            unsigned p = w->act[j];
            sg[j] = ed.cu[p] == u ? 0 : edge_sign(&ed, p, u, 1);
            val[j] = sg[j] ? w->f[ed.lo][p] + u * (w->f[ed.hi][p] - w->f[ed.lo][p]) : 0;
        }
        bool kept = cut;                  /* a corner of what the cut leaves */
        for (unsigned unit = 0; unit < w->nunits && !kept; unit++)
            kept = edge_face_changes(&ed, unit, u);
        w->kept[id] = kept;
    }
    return true;
}

/* ------------------------------------------------------------------------------------------ */
/* The arrangement: every active plane splits every cell it crosses */

/* The vertex where the cell edge v -> x (on triangle edge e, or inside when e < 0) crosses
 * active plane j: the edge's own point, or one interior point shared by both cells. */
static int crossing(struct clip_split *s, unsigned v, unsigned x, int e, unsigned j)
{
    struct clip_ws *w = s->ws;
    if (e >= 0 && w->edgevert[e][j] >= 0)
        return w->edgevert[e][j];
    unsigned a = v < x ? v : x, b = v < x ? x : v;
    for (size_t k = 0; k < w->nmemo; k++)
        if (w->memo[k].a == a && w->memo[k].b == b)
            return (int)w->memo[k].id;
    const signed char *sa = vsg(w, a), *sb = vsg(w, b);
    double va = vval(w, a)[j], vb = vval(w, b)[j];
    double ma = va * sa[j] > 0 ? fabs(va) : 0, mb = vb * sb[j] > 0 ? fabs(vb) : 0;
    double t = ma + mb > 0 ? ma / (ma + mb) : 0.5;
    struct clip_recipe r = { .kind = CLIP_V_INNER };
    if (w->act[j] >= w->nplanes)
        r.cut = (unsigned char)(w->act[j] - w->nplanes + 1);
    for (int k = 0; k < 3; k++)
        r.w[k] = s->v[a].w[k] + t * (s->v[b].w[k] - s->v[a].w[k]);
    int id = new_vertex(s, &r, -1);
    if (id < 0 || !GROW(w->memo, w->cap_memo, w->nmemo + 1))
        return -1;
    w->memo[w->nmemo++] = (struct memo){ a, b, (unsigned)id };
    sa = vsg(w, a);                       /* new_vertex may have moved the arrays */
    sb = vsg(w, b);
    signed char *sg = vsg(w, (size_t)id);
    double *val = vval(w, (size_t)id);
    for (unsigned k = 0; k < w->m; k++) {
        unsigned p = w->act[k];
        val[k] = r.w[0] * w->f[0][p] + r.w[1] * w->f[1][p] + r.w[2] * w->f[2][p];
        if (k == j)
            sg[k] = 0, val[k] = 0;
        else if (sa[k] == sb[k] || sb[k] == 0)
            sg[k] = sa[k];
        else if (sa[k] == 0)
            sg[k] = sb[k];
        else
            sg[k] = val[k] > 0 ? 1 : val[k] < 0 ? -1 : 0;
    }
    return id;
}

/* Append the part of cell c on side `side` of active plane j to buffer dst. */
static bool emit_side(struct clip_split *s, const struct cell *c, int src, int dst,
                      unsigned j, int side)
{
    struct clip_ws *w = s->ws;
    size_t start = w->ncv[dst];
    if (!GROW(w->cv[dst], w->cap_cv[dst], start + 2 * c->n + 2))
        return false;
    if (!GROW(w->ce[dst], w->cap_ce[dst], start + 2 * c->n + 2))
        return false;
    size_t n = start;
    for (unsigned k = 0; k < c->n; k++) {
        unsigned v = w->cv[src][c->first + k], x = w->cv[src][c->first + (k + 1) % c->n];
        int e = w->ce[src][c->first + k];
        int sv = side * vsg(w, v)[j], sx = side * vsg(w, x)[j];
        if (sv >= 0) {
            w->cv[dst][n] = v;
            w->ce[dst][n++] = (signed char)(sx >= 0 || sv > 0 ? e : -1);
        }
        if (sv * sx < 0) {
            int id = crossing(s, v, x, e, j);
            if (id < 0)
                return false;
            w->cv[dst][n] = (unsigned)id;
            w->ce[dst][n++] = (signed char)(sv < 0 ? e : -1);
        }
    }
    if (n - start < 3)
        return true;                      /* nothing of the cell on this side */
    if (!GROW(w->cell[dst], w->cap_cell[dst], w->ncell[dst] + 1))
        return false;
    struct cell *out = &w->cell[dst][w->ncell[dst]++];
    *out = *c;
    out->first = (unsigned)start;
    out->n = (unsigned)(n - start);
    out->side[j] = (signed char)side;
    w->ncv[dst] = n;
    return true;
}

static bool split_pass(struct clip_split *s, unsigned j, int src)
{
    struct clip_ws *w = s->ws;
    int dst = src ^ 1;
    w->ncell[dst] = w->ncv[dst] = 0;
    w->nmemo = 0;
    for (size_t ci = 0; ci < w->ncell[src]; ci++) {
        struct cell c = w->cell[src][ci];
        bool anyp = false, anyn = false;
        for (unsigned k = 0; k < c.n; k++) {
            signed char sg = vsg(w, w->cv[src][c.first + k])[j];
            anyp |= sg > 0;
            anyn |= sg < 0;
        }
        bool cut = w->act[j] >= w->nplanes;    /* a cut plane: only its inside stays */
        if (anyp && anyn) {
            if (!emit_side(s, &c, src, dst, j, 1) || (!cut && !emit_side(s, &c, src, dst, j, -1)))
                return false;
            continue;
        }
        if (cut && anyn)
            continue;
        /* Not crossed: copy it, on the side its vertices are. */
        size_t start = w->ncv[dst];
        if (!GROW(w->cv[dst], w->cap_cv[dst], start + c.n))
            return false;
        if (!GROW(w->ce[dst], w->cap_ce[dst], start + c.n) ||
            !GROW(w->cell[dst], w->cap_cell[dst], w->ncell[dst] + 1))
            return false;
        memcpy(w->cv[dst] + start, w->cv[src] + c.first, c.n * sizeof(unsigned));
        memcpy(w->ce[dst] + start, w->ce[src] + c.first, c.n);
        w->ncv[dst] += c.n;
        c.first = (unsigned)start;
        c.side[j] = anyn ? -1 : 1;
        w->cell[dst][w->ncell[dst]++] = c;
    }
    return true;
}

/* ------------------------------------------------------------------------------------------ */
/* Faces of the cells, and one piece per face tuple */

/* The face of a region of the triangle whose weights average to `wsum`, by core's selection
 * of its direction there: for cells whose sides match no face (only through rounding). */
static int face_at(const struct clip_ws *w, unsigned unit, const double wsum[3])
{
    double d[3];
    for (int i = 0; i < 3; i++)
        d[i] = wsum[0] * w->dir[0][3 * unit + i] + wsum[1] * w->dir[1][3 * unit + i] +
               wsum[2] * w->dir[2][3 * unit + i];
    return cs_cube_select_d(d, NULL, NULL);
}

/* The face tuple of a region on side side[j] of every active plane j whose corners are the
 * vertices ids[0..n-1] (their weights for face_at, where the sides match no face). */
static uint32_t tuple_of(const struct clip_split *s, const signed char *side, const unsigned *ids,
                         unsigned n, signed char face[CLIP_MAX_UNITS])
{
    const struct clip_ws *w = s->ws;
    uint64_t pos = 0, neg = 0;
    for (int i = 0; i < 3; i++) {
        pos |= w->cls[i].pos;
        neg |= w->cls[i].neg;
    }
    for (unsigned j = 0; j < w->m; j++) {
        uint64_t bit = UINT64_C(1) << w->act[j];
        pos &= ~bit;
        neg &= ~bit;
        if (side[j] > 0)
            pos |= bit;
        else
            neg |= bit;
    }
    uint32_t t = 0;
    for (unsigned u = 0; u < w->nunits; u++) {
        int f = face_of_bits(pos, neg, u);
        if (f < 0) {
            double ws[3] = { 0, 0, 0 };
            for (unsigned k = 0; k < n; k++)
                for (int i = 0; i < 3; i++)
                    ws[i] += s->v[ids[k]].w[i] / n;
            f = face_at(w, u, ws);
        }
        face[u] = (signed char)f;
        t |= (uint32_t)(f + 1) << (3 * u);
    }
    return t;
}

static uint32_t cell_tuple(const struct clip_split *s, const struct cell *c, int buf,
                           signed char face[CLIP_MAX_UNITS])
{
    return tuple_of(s, c->side, s->ws->cv[buf] + c->first, c->n, face);
}

static bool reserve_out(struct clip_split *s, size_t npoly, size_t npiece)
{
    struct clip_ws *w = s->ws;
    size_t cap = w->cap_poly;
    if (npoly > cap) {
        size_t n = cap ? cap : 32;
        while (n < npoly)
            n *= 2;
        void *p = realloc(s->poly, n * sizeof *s->poly);
        if (!p)
            return false;
        s->poly = p;
        if (!(p = realloc(s->edge, n)))
            return false;
        s->edge = p;
        w->cap_poly = n;
    }
    return GROW(s->piece, w->cap_piece, npiece);
}

/* The boundary of the union of the cells with tuple `t`: their edges on the triangle's
 * edges and their edges whose twin is not in a cell of the same tuple. */
static bool collect_boundary(struct clip_split *s, int buf, const uint32_t *tuples, uint32_t t)
{
    struct clip_ws *w = s->ws;
    w->nhe = 0;
    for (size_t ci = 0; ci < w->ncell[buf]; ci++) {
        if (tuples[ci] != t)
            continue;
        const struct cell *c = &w->cell[buf][ci];
        for (unsigned k = 0; k < c->n; k++) {
            unsigned a = w->cv[buf][c->first + k], b = w->cv[buf][c->first + (k + 1) % c->n];
            int e = w->ce[buf][c->first + k];
            bool inner_twin = false;
            for (size_t cj = 0; cj < w->ncell[buf] && e < 0 && !inner_twin; cj++) {
                if (tuples[cj] != t || cj == ci)
                    continue;
                const struct cell *d = &w->cell[buf][cj];
                for (unsigned q = 0; q < d->n && !inner_twin; q++)
                    inner_twin = w->cv[buf][d->first + q] == b &&
                                 w->cv[buf][d->first + (q + 1) % d->n] == a;
            }
            if (inner_twin)
                continue;
            if (!GROW(w->he, w->cap_he, w->nhe + 1))
                return false;
            w->he[w->nhe++] = (struct hedge){ a, b, 0, (signed char)e, false };
        }
    }
    return true;
}

static bool add_piece(struct clip_split *s, size_t first, const signed char face[])
{
    struct clip_ws *w = s->ws;
    if (w->npoly - first < 3) {
        w->npoly = first;
        return true;
    }
    if (!reserve_out(s, w->npoly, s->npiece + 1))
        return false;
    struct clip_piece *pc = &s->piece[s->npiece++];
    pc->first = (unsigned)first;
    pc->count = (unsigned)(w->npoly - first);
    memcpy(pc->face, face, w->nunits);
    return true;
}

/* Each cell of tuple t on its own (when the union's boundary is not one simple chain). */
static bool cells_as_pieces(struct clip_split *s, int buf, const uint32_t *tuples, uint32_t t,
                            const signed char face[])
{
    struct clip_ws *w = s->ws;
    for (size_t ci = 0; ci < w->ncell[buf]; ci++) {
        if (tuples[ci] != t)
            continue;
        const struct cell *c = &w->cell[buf][ci];
        size_t first = w->npoly;
        if (!reserve_out(s, first + c->n, s->npiece))
            return false;
        memcpy(s->poly + first, w->cv[buf] + c->first, c->n * sizeof(unsigned));
        memcpy(s->edge + first, w->ce[buf] + c->first, c->n);
        w->npoly = first + c->n;
        if (!add_piece(s, first, face))
            return false;
    }
    return true;
}

/* Whether the boundary vertex between half-edges `in` and `out` may go: it lies inside one
 * triangle edge where, by that edge's own data, the face tuple does not change. */
static bool droppable(const struct clip_ws *w, const struct hedge *in, const struct hedge *out)
{
    unsigned x = out->a;
    return in->edge >= 0 && in->edge == out->edge && w->vedge[x] == out->edge && !w->kept[x];
}

/* Whether the boundary vertex x between half-edges `in` and `out` of tuple t's union may go
 * because it lies inside the union's edge along a cut plane: a point where another plane
 * crosses the cut without changing the faces.  Nothing lies beyond the cut, so only the
 * pieces of the same triangle could need it: none of another tuple has it as a corner.  Its
 * rounded position would make the piece's polygon bend along the cut, and a bend inwards a
 * fan triangle of the wrong winding that covers pixels outside the piece (seed 22152). */
static bool droppable_on_cut(const struct clip_split *s, int buf, const uint32_t *tuples,
                             uint32_t t, const struct hedge *in, const struct hedge *out)
{
    const struct clip_ws *w = s->ws;
    unsigned x = out->a;
    if (in->edge >= 0 || out->edge >= 0 || s->v[x].kind != CLIP_V_INNER || !s->v[x].cut)
        return false;
    unsigned p = w->nplanes + s->v[x].cut - 1, j = 0;
    while (j < w->m && w->act[j] != p)
        j++;
    if (j == w->m || w->sg[(size_t)in->a * SPLIT_PLANES + j] != 0 ||
        w->sg[(size_t)x * SPLIT_PLANES + j] != 0 || w->sg[(size_t)out->b * SPLIT_PLANES + j] != 0)
        return false;
    for (size_t ci = 0; ci < w->ncell[buf]; ci++) {
        const struct cell *c = &w->cell[buf][ci];
        for (unsigned k = 0; k < c->n && tuples[ci] != t; k++)
            if (w->cv[buf][c->first + k] == x)
                return false;
    }
    return true;
}

/* The union of the cells with tuple t as pieces: its boundary chains, with the triangle-edge
 * points where nothing changes taken out. */
static bool merge_tuple(struct clip_split *s, int buf, const uint32_t *tuples, uint32_t t,
                        const signed char face[])
{
    struct clip_ws *w = s->ws;
    if (!collect_boundary(s, buf, tuples, t))
        return false;
    /* A simple chain: every boundary vertex starts one half-edge and ends one. */
    for (size_t h = 0; h < w->nhe; h++) {
        int nsucc = 0, npred = 0;
        for (size_t k = 0; k < w->nhe; k++) {
            if (w->he[k].a == w->he[h].b) {
                w->he[h].next = (unsigned)k;
                nsucc++;
            }
            npred += w->he[k].b == w->he[h].a;
        }
        if (nsucc != 1 || npred != 1) {
            s->fallbacks++;
            return cells_as_pieces(s, buf, tuples, t, face);
        }
    }
    for (size_t h0 = 0; h0 < w->nhe; h0++) {
        if (w->he[h0].used)
            continue;
        size_t first = w->npoly, h = h0, prev = h0;
        while (w->he[prev].next != h0)     /* the half-edge entering h0 */
            prev = w->he[prev].next;
        do {
            struct hedge *e = &w->he[h];
            e->used = true;
            if (!droppable(w, &w->he[prev], e) &&
                !droppable_on_cut(s, buf, tuples, t, &w->he[prev], e)) {
                if (!reserve_out(s, w->npoly + 1, s->npiece))
                    return false;
                s->poly[w->npoly] = e->a;
                s->edge[w->npoly++] = e->edge;
            }
            prev = h;
            h = e->next;
        } while (h != h0 && !w->he[h].used);
        if (!add_piece(s, first, face))
            return false;
    }
    return true;
}

static bool merge_cells(struct clip_split *s, int buf)
{
    struct clip_ws *w = s->ws;
    size_t nc = w->ncell[buf];
    uint32_t tuples_small[64], *tuples = nc <= 64 ? tuples_small : malloc(nc * sizeof *tuples);
    signed char faces_small[64][CLIP_MAX_UNITS], (*faces)[CLIP_MAX_UNITS] =
        nc <= 64 ? faces_small : malloc(nc * sizeof *faces);
    bool ok = tuples && faces;
    for (size_t ci = 0; ok && ci < nc; ci++)
        tuples[ci] = cell_tuple(s, &w->cell[buf][ci], buf, faces[ci]);
    /* The common case: no two cells share a tuple and no triangle-edge point needs to go; then
     * the cells are the pieces. */
    bool distinct = ok;
    for (size_t ci = 0; distinct && ci < nc; ci++) {
        for (size_t cj = 0; cj < ci && distinct; cj++)
            distinct = tuples[cj] != tuples[ci];
        const struct cell *c = &w->cell[buf][ci];
        for (unsigned k = 0; k < c->n && distinct; k++) {
            unsigned v = w->cv[buf][c->first + k];
            distinct = w->vedge[v] < 0 || w->kept[v];
        }
    }
    for (size_t ci = 0; distinct && ok && ci < nc; ci++)
        ok = cells_as_pieces(s, buf, tuples, tuples[ci], faces[ci]);
    for (size_t ci = 0; ok && !distinct && ci < nc; ci++) {
        bool seen = false;
        for (size_t cj = 0; cj < ci && !seen; cj++)
            seen = tuples[cj] == tuples[ci];
        if (!seen)
            ok = merge_tuple(s, buf, tuples, tuples[ci], faces[ci]);
    }
    if (tuples != tuples_small)
        free(tuples);
    if (faces != faces_small)
        free(faces);
    return ok;
}

/* ------------------------------------------------------------------------------------------ */
/* One plane crossed: the arrangement's result, built directly
 *
 * Where one face plane alone crosses the triangle (89% of a turning sphere's split triangles)
 * and the two sides lie in different faces, the arrangement is two cells, the + side then the
 * - side, each with the triangle's edge points where the plane crosses them, and the cells are
 * the pieces.  split_one_plane builds exactly those (the same recipes, ids, order and edge
 * marks; test_clip_split compares the two for every triangle it draws) without the cell
 * buffers; any other case goes to the arrangement. */

bool clip_split_arrangement_only;

/* One side of the plane: the triangle's corners on that side (or on the plane) and the
 * points where its edges cross it, as emit_side orders and marks them. */
static unsigned one_side(const signed char sg[3], const int ev[3], int side, unsigned ids[4],
                         signed char edges[4])
{
    unsigned n = 0;
    for (int k = 0; k < 3; k++) {
        int x = (k + 1) % 3, sv = side * sg[k], sx = side * sg[x];
        if (sv >= 0) {
            ids[n] = (unsigned)k;
            edges[n++] = (signed char)(sx >= 0 || sv > 0 ? k : -1);
        }
        if (sv * sx < 0) {
            ids[n] = (unsigned)ev[k];
            edges[n++] = (signed char)(sv < 0 ? k : -1);
        }
    }
    return n;
}

/* edge_face_changes for the edge lo-hi that plane p alone crosses (strictly: from lo's side
 * to hi's): every other plane keeps one side along it, lo's or else hi's, and one that is zero
 * at both ends counts as either side.  The same decision from the ends' class bits. */
static bool face_changes_on_edge(const struct clip_ws *w, int lo, int hi, unsigned p,
                                 unsigned unit)
{
    unsigned sh = CLIP_UNIT_PLANES * unit;
    unsigned lp = (unsigned)(w->cls[lo].pos >> sh) & 63u, ln = (unsigned)(w->cls[lo].neg >> sh) & 63u;
    unsigned hp = (unsigned)(w->cls[hi].pos >> sh) & 63u, hn = (unsigned)(w->cls[hi].neg >> sh) & 63u;
    unsigned bp = lp | (hp & ~(lp | ln)), bn = ln | (hn & ~(lp | ln));   /* just before u */
    unsigned ap = bp, an = bn, zero = 63u & ~(bp | bn);                 /* just after u */
    if (p / CLIP_UNIT_PLANES == unit) {
        unsigned bit = 1u << (p % CLIP_UNIT_PLANES);
        ap = (bp & ~bit) | (hp & bit);
        an = (bn & ~bit) | (hn & bit);
    }
    for (unsigned zp = zero;; zp = (zp - 1) & zero) {   /* every side of the zero planes */
        unsigned zn = zero & ~zp;
        if (signs_face[(bp | zp) | (bn | zn) << CLIP_UNIT_PLANES] !=
            signs_face[(ap | zp) | (an | zn) << CLIP_UNIT_PLANES])
            return true;
        if (!zp)
            return false;
    }
}

/* 1: done; 0: the arrangement must do it (s as setup left it); -1: out of memory. */
static int split_one_plane(struct clip_split *s)
{
    struct clip_ws *w = s->ws;
    unsigned p = w->act[0];
    signed char sg[3] = { vsg(w, 0)[0], vsg(w, 1)[0], vsg(w, 2)[0] };
    int ev[3] = { -1, -1, -1 };
    for (int e = 0; e < 3; e++) {
        if (sg[e] * sg[(e + 1) % 3] >= 0)
            continue;                     /* no point on this edge (add_edge_vertices) */
        int lo, hi;                       /* (the ends differ: their sides do) */
        canonical_ends(w, e, &lo, &hi);
        double u = crossing_u(w, lo, hi, p);
        bool kept = false;
        for (unsigned unit = 0; unit < w->nunits && !kept; unit++)
            kept = face_changes_on_edge(w, lo, hi, p, unit);
        if (!kept)
            break;                        /* a point merge_cells may drop */
        struct clip_recipe r = { .kind = CLIP_V_EDGE, .a = (unsigned char)lo,
                                 .b = (unsigned char)hi, .u = u };
        r.w[lo] = 1 - u;
        r.w[hi] = u;
        if ((ev[e] = new_vertex(s, &r, e)) < 0)
            return -1;
    }
    unsigned ids[2][4], n[2];
    signed char edges[2][4], face[2][CLIP_MAX_UNITS];
    uint32_t t[2];
    bool ok = true;
    for (int k = 0; k < 3; k++)
        ok &= sg[k] * sg[(k + 1) % 3] >= 0 || ev[k] >= 0;
    for (int c = 0; c < 2 && ok; c++) {
        signed char side = c ? -1 : 1;
        n[c] = one_side(sg, ev, side, ids[c], edges[c]);
        t[c] = tuple_of(s, &side, ids[c], n[c], face[c]);
        ok = n[c] >= 3;
    }
    if (!ok || t[0] == t[1]) {
        s->nv = 3;                        /* the arrangement starts again after setup */
        return 0;
    }
    if (!reserve_out(s, n[0] + n[1], 2))
        return -1;
    for (int c = 0; c < 2; c++) {
        size_t first = w->npoly;
        memcpy(s->poly + first, ids[c], n[c] * sizeof *ids[c]);
        memcpy(s->edge + first, edges[c], n[c]);
        w->npoly = first + n[c];
        if (!add_piece(s, first, face[c]))
            return -1;
    }
    return 1;
}

/* ------------------------------------------------------------------------------------------ */

static bool setup(struct clip_split *s, unsigned nunits, const float *const dir[3],
                  unsigned ncut, const double cut[][3])
{
    if (!s->ws && !(s->ws = calloc(1, sizeof *s->ws)))
        return false;
    struct clip_ws *w = s->ws;
    w->nunits = nunits;
    w->nplanes = CLIP_UNIT_PLANES * nunits;
    uint64_t pos = 0, neg = 0;
    for (int i = 0; i < 3; i++) {
        w->dir[i] = dir[i];
        clip_classify(nunits, dir[i], &w->cls[i]);
        pos |= w->cls[i].pos;
        neg |= w->cls[i].neg;
        for (unsigned u = 0; u < nunits; u++) {
            /* plane_value of the unit's six planes, planes[] spelled out: d[a] + sb d[b]
             * with sb = -1 is d[a] - d[b] exactly. */
            const float *d = dir[i] + 3 * u;
            double x = d[0], y = d[1], z = d[2], *f = w->f[i] + CLIP_UNIT_PLANES * u;
            f[0] = x - y;
            f[1] = x + y;
            f[2] = x - z;
            f[3] = x + z;
            f[4] = y - z;
            f[5] = y + z;
        }
        /* The cut planes after the units' planes, their sides from their values. */
        for (unsigned k = 0; k < ncut; k++) {
            unsigned p = w->nplanes + k;
            double v = cut[k][i];
            w->f[i][p] = v;
            w->cls[i].pos |= (uint64_t)(v > 0) << p;
            w->cls[i].neg |= (uint64_t)(v < 0) << p;
            pos |= (uint64_t)(v > 0) << p;
            neg |= (uint64_t)(v < 0) << p;
        }
    }
    w->nall = w->nplanes + ncut;
    w->m = 0;
    for (unsigned p = 0; p < w->nall; p++)
        if ((pos & neg) >> p & 1)
            w->act[w->m++] = p;
    s->nv = 0;
    s->npiece = 0;
    s->fallbacks = 0;
    w->npoly = 0;
    for (int i = 0; i < 3; i++) {
        struct clip_recipe r = { .kind = CLIP_V_ORIG, .a = (unsigned char)i };
        r.w[i] = 1;
        if (new_vertex(s, &r, -1) < 0)
            return false;
        signed char *sg = vsg(w, (size_t)i);
        double *val = vval(w, (size_t)i);
        for (unsigned j = 0; j < w->m; j++) {
            sg[j] = sign_of(w->cls[i].pos, w->cls[i].neg, w->act[j]);
            val[j] = w->f[i][w->act[j]];
        }
    }
    return true;
}

int clip_split_add_vertex(struct clip_split *s, const struct clip_recipe *r)
{
    if (!s->ws || !reserve_vertices(s, s->nv + 1))
        return -1;
    s->v[s->nv] = *r;
    return (int)s->nv++;
}

bool clip_split_insert_corner(struct clip_split *s, size_t piece, unsigned after, unsigned id,
                              unsigned apex)
{
    struct clip_ws *w = s->ws;
    struct clip_piece *pc = &s->piece[piece];
    unsigned n = pc->count + 1;
    size_t first = w->npoly;
    if (apex >= n || after >= pc->count || !reserve_out(s, first + n, s->npiece))
        return false;
    for (unsigned k = 0; k < n; k++) {
        unsigned j = (apex + k) % n;      /* position j of the polygon with the corner in */
        unsigned src = j <= after ? j : j - 1;
        s->poly[first + k] = j == after + 1 ? id : s->poly[pc->first + src];
        /* The two edges either side of the new corner replace edge `after`: inside. */
        s->edge[first + k] = j == after || j == after + 1 ? -1 : s->edge[pc->first + src];
    }
    pc->first = (unsigned)first;
    pc->count = n;
    w->npoly = first + n;
    return true;
}

size_t clip_split_triangle(struct clip_split *s, unsigned nunits, const float *const dir[3])
{
    return clip_split_triangle_cut(s, nunits, dir, 0, NULL) ? s->npiece : 0;
}

bool clip_split_triangle_cut(struct clip_split *s, unsigned nunits, const float *const dir[3],
                             unsigned ncut, const double cut[][3])
{
    if (nunits > CLIP_MAX_UNITS || ncut > CLIP_MAX_CUTS || !setup(s, nunits, dir, ncut, cut))
        return false;
    struct clip_ws *w = s->ws;
    if (w->m == 1 && w->act[0] < w->nplanes && !clip_split_arrangement_only) {
        int done = split_one_plane(s);
        if (done)
            return done > 0;
    }
    for (int e = 0; e < 3; e++)
        if (!add_edge_vertices(s, e))
            return false;
    /* The first cell: the triangle, vertex k's edge to k+1 being triangle edge k. */
    if (!GROW(w->cell[0], w->cap_cell[0], 1) || !GROW(w->cv[0], w->cap_cv[0], 3) ||
        !GROW(w->ce[0], w->cap_ce[0], 3))
        return false;
    w->ncell[0] = 1;
    w->ncv[0] = 3;
    memset(&w->cell[0][0], 0, sizeof w->cell[0][0]);
    w->cell[0][0].n = 3;
    for (int k = 0; k < 3; k++) {
        w->cv[0][k] = (unsigned)k;
        w->ce[0][k] = (signed char)k;
    }
    int buf = 0;
    for (unsigned j = 0; j < w->m; j++, buf ^= 1)
        if (!split_pass(s, j, buf))
            return false;
    return merge_cells(s, buf);
}

/* ------------------------------------------------------------------------------------------ */
/* Segments */

size_t clip_split_segment(unsigned nunits, const float *d0, const float *d1,
                          double u[CLIP_MAX_PLANES], signed char faces[][CLIP_MAX_UNITS])
{
    struct clip_vclass c0, c1;
    clip_classify(nunits, d0, &c0);
    clip_classify(nunits, d1, &c1);
    unsigned np = CLIP_UNIT_PLANES * nunits;
    double cu[CLIP_MAX_PLANES], cand[CLIP_MAX_PLANES];
    size_t n = 0;
    for (unsigned p = 0; p < np; p++) {
        signed char s0 = sign_of(c0.pos, c0.neg, p), s1 = sign_of(c1.pos, c1.neg, p);
        cu[p] = -1;
        if (s0 * s1 < 0) {
            double a = plane_value(d0, p), b = plane_value(d1, p), t = a / (a - b);
            cu[p] = t < 0 ? 0 : t > 1 ? 1 : t;
            size_t k = n++;
            while (k > 0 && cand[k - 1] > cu[p]) {
                cand[k] = cand[k - 1];
                k--;
            }
            cand[k] = cu[p];
        }
    }
    /* Intervals between the distinct crossings; keep a breakpoint only where faces change. */
    size_t m = 0;
    double lo = 0;
    bool first = true;
    for (size_t k = 0; k <= n; k++) {
        if (k < n && k > 0 && cand[k] == cand[k - 1])
            continue;
        double hi = k < n ? cand[k] : 1;
        signed char f[CLIP_MAX_UNITS];
        for (unsigned un = 0; un < nunits; un++) {
            signed char sg[CLIP_UNIT_PLANES];
            for (int q = 0; q < CLIP_UNIT_PLANES; q++) {
                unsigned p = CLIP_UNIT_PLANES * un + (unsigned)q;
                signed char s0 = sign_of(c0.pos, c0.neg, p), s1 = sign_of(c1.pos, c1.neg, p);
                sg[q] = cu[p] < 0 ? (s0 ? s0 : s1) : cu[p] <= lo ? s1 : s0;
            }
            int face = face_of_signs(sg);
            if (face < 0) {
                double mid = 0.5 * (lo + hi), d[3];
                for (int i = 0; i < 3; i++)
                    d[i] = d0[3 * un + i] + mid * ((double)d1[3 * un + i] - d0[3 * un + i]);
                face = cs_cube_select_d(d, NULL, NULL);
            }
            f[un] = (signed char)face;
        }
        if (first) {
            memcpy(faces[0], f, nunits);
            first = false;
        } else if (memcmp(faces[m], f, nunits) != 0) {
            u[m++] = lo;
            memcpy(faces[m], f, nunits);
        }
        lo = hi;
    }
    return m;
}
