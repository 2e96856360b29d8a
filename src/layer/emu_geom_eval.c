/* SPDX-License-Identifier: MIT */
/** \file emu_geom_eval.c — evaluators under emulation: maps read back from the host, evaluated here.
 *
 * glMap1/glMap2/glMapGrid and the map enables are host state (never intercepted; compiled into
 * display lists by the host).  An emulated evaluation reads them back once per draw
 * (glIsEnabled(GL_MAP1_*), glGetMapdv ORDER/DOMAIN/COEFF, GL_AUTO_NORMAL, GL_MAPn_GRID_*) and
 * evaluates the Bernstein polynomials in double precision (emu_bezier.c).
 *
 * GL 2.1, 5.1: "For color, color index, normal, and texture coordinates the GL uses evaluated
 * values instead of current values for those evaluations that are enabled, and current values
 * otherwise ... the evaluated values do not update the current values."  Only the highest of
 * the vertex (VERTEX_4 over VERTEX_3) and texture (TEXTURE_COORD_4 ... _1) maps is evaluated;
 * no vertex is issued when no vertex map is enabled.  Evaluated texture coordinates are those
 * of unit 0 (as the host does).
 */
#include "emu_geom.h"
#include "emu_bezier.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

struct map_kind {
    GLenum target[2][4];           /* per dimension, highest first; 0 ends */
    int k[4];
};

static const struct map_kind vertex_maps = {
    { { GL_MAP1_VERTEX_4, GL_MAP1_VERTEX_3 }, { GL_MAP2_VERTEX_4, GL_MAP2_VERTEX_3 } }, { 4, 3 } };
static const struct map_kind tex_maps = {
    { { GL_MAP1_TEXTURE_COORD_4, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_2,
        GL_MAP1_TEXTURE_COORD_1 },
      { GL_MAP2_TEXTURE_COORD_4, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_2,
        GL_MAP2_TEXTURE_COORD_1 } },
    { 4, 3, 2, 1 } };
static const struct map_kind color_maps = { { { GL_MAP1_COLOR_4 }, { GL_MAP2_COLOR_4 } }, { 4 } };
static const struct map_kind normal_maps = { { { GL_MAP1_NORMAL }, { GL_MAP2_NORMAL } }, { 3 } };

/* The enabled map of a kind, read back; false when none is enabled. */
static bool read_map(struct cs_context *c, int dim, const struct map_kind *kind,
                     struct cs_geom_map *m)
{
    const struct cs_host *h = c->host;
    for (int i = 0; i < 4 && kind->target[dim - 1][i]; i++) {
        GLenum t = kind->target[dim - 1][i];
        if (!h->glIsEnabled(t))
            continue;
        GLint order[2] = { 1, 1 };
        h->glGetMapiv(t, GL_ORDER, order);
        for (int d = 0; d < dim; d++)
            order[d] = order[d] < 1 ? 1 : order[d] > CS_BEZIER_MAX_ORDER ? CS_BEZIER_MAX_ORDER : order[d];
        size_t n = (size_t)order[0] * (size_t)(dim == 2 ? order[1] : 1) * (size_t)kind->k[i];
        if (n > m->coef_cap) {
            double *p = realloc(m->coef, n * sizeof *p);
            if (!p)
                return false;
            m->coef = p;
            m->coef_cap = n;
        }
        h->glGetMapdv(t, GL_COEFF, m->coef);
        h->glGetMapdv(t, GL_DOMAIN, m->dom);
        m->order[0] = order[0];
        m->order[1] = dim == 2 ? order[1] : 1;
        m->k = kind->k[i];
        return true;
    }
    return false;
}

static struct cs_geom_eval *eval_state(struct cs_context *c, struct cs_geom *g, int dim)
{
    struct cs_geom_eval *e = &g->eval[dim - 1];
    if (e->valid)
        return e;
    const struct cs_host *h = c->host;
    e->has_vertex = read_map(c, dim, &vertex_maps, &e->vertex);
    e->has_tex = read_map(c, dim, &tex_maps, &e->tex);
    e->has_color = read_map(c, dim, &color_maps, &e->color);
    e->has_normal = read_map(c, dim, &normal_maps, &e->normal);
    e->auto_normal = dim == 2 && h->glIsEnabled(GL_AUTO_NORMAL);
    GLint n[2] = { 1, 1 };
    if (dim == 1) {
        h->glGetDoublev(GL_MAP1_GRID_DOMAIN, e->grid);
        h->glGetIntegerv(GL_MAP1_GRID_SEGMENTS, n);
    } else {
        h->glGetDoublev(GL_MAP2_GRID_DOMAIN, e->grid);
        h->glGetIntegerv(GL_MAP2_GRID_SEGMENTS, n);
    }
    e->grid_n[0] = n[0];
    e->grid_n[1] = n[1];
    e->valid = true;
    return e;
}

void cs_geom_eval_invalidate(struct cs_geom *g)
{
    g->eval[0].valid = g->eval[1].valid = false;
}

void cs_geom_eval_free(struct cs_geom *g)
{
    for (int d = 0; d < 2; d++) {
        struct cs_geom_eval *e = &g->eval[d];
        free(e->vertex.coef);
        free(e->color.coef);
        free(e->normal.coef);
        free(e->tex.coef);
    }
}

/* "u' = (u − u1)/(u2 − u1)" (5.1), per map: each map has its own domain. */
static double normalize(double u, double u1, double u2)
{
    return u2 != u1 ? (u - u1) / (u2 - u1) : 0.0;
}

/* Evaluate map m at (u, v) into out[m->k] (and, with du/dv, its partials). */
static void eval_map(const struct cs_geom_map *m, int dim, double u, double v, double *out,
                     double *du, double *dv)
{
    double s = normalize(u, m->dom[0], m->dom[1]);
    if (dim == 1) {
        cs_bezier1(m->coef, m->order[0], m->k, s, out, du);
        return;
    }
    double t = normalize(v, m->dom[2], m->dom[3]);
    cs_bezier2(m->coef, m->order[0], m->order[1], m->k, s, t, out, du, dv);
}

/* The vertex an evaluation makes from the maps' values at one point (NULL: map not enabled):
 * the current values, with the evaluated ones instead where a map is enabled.  Returns the
 * CS_ATTR_* it evaluated. */
static unsigned eval_vertex(const struct cs_geom *g, const struct cs_geom_eval *e, int dim,
                            const double *col, const double *nrm, const double *tex,
                            const double *pos, const double *du, const double *dv,
                            struct cs_emu_vertex *x)
{
    unsigned attrs = 0;
    *x = g->cur;
    if (col) {
        for (int i = 0; i < 4; i++)
            x->color[i] = (GLfloat)col[i];
        attrs |= CS_ATTR_COLOR;
    }
    if (nrm) {
        for (int i = 0; i < 3; i++)
            x->normal[i] = (GLfloat)nrm[i];
        attrs |= CS_ATTR_NORMAL;
    }
    if (tex) {
        GLfloat t[4] = { 0, 0, 0, 1 };
        for (int i = 0; i < e->tex.k; i++)
            t[i] = (GLfloat)tex[i];
        memcpy(x->tex[0], t, sizeof t);
        attrs |= CS_ATTR_TEX0;
    }
    for (int i = 0; i < 4; i++)
        x->pos[i] = i < e->vertex.k ? (GLfloat)pos[i] : 1.0F;
    if (du && dv && dim == 2) {
        /* "If AUTO_NORMAL is enabled, analytic normals are computed when MAP2_VERTEX_3 or
         * MAP2_VERTEX_4 are used": they replace the normal. */
        double n[3];
        cs_bezier_normal(pos, du, dv, e->vertex.k, n);
        for (int i = 0; i < 3; i++)
            x->normal[i] = (GLfloat)n[i];
        attrs |= CS_ATTR_NORMAL;
    }
    return attrs;
}

void cs_geom_eval_coord(struct cs_context *c, struct cs_geom *g, int dim, double u, double v)
{
    struct cs_geom_eval *e = eval_state(c, g, dim);
    if (!e->has_vertex)
        return;                      /* "no vertex is generated" without a vertex map */
    double col[4], nrm[3], tex[4], pos[4] = { 0, 0, 0, 1 }, du[4], dv[4];
    bool an = e->auto_normal && dim == 2;
    if (e->has_color)
        eval_map(&e->color, dim, u, v, col, NULL, NULL);
    if (e->has_normal)
        eval_map(&e->normal, dim, u, v, nrm, NULL, NULL);
    if (e->has_tex)
        eval_map(&e->tex, dim, u, v, tex, NULL, NULL);
    eval_map(&e->vertex, dim, u, v, pos, an ? du : NULL, an ? dv : NULL);
    struct cs_emu_vertex *x = cs_geom_reserve(g, 1);
    if (x)
        g->attrs |= eval_vertex(g, e, dim, e->has_color ? col : NULL, e->has_normal ? nrm : NULL,
                                e->has_tex ? tex : NULL, pos, an ? du : NULL, an ? dv : NULL, x);
}

/* "∆u = (u2 − u1)/n ... the one absolute numeric requirement is that if i = n, then the value
 * computed from i·∆u + u1 is exactly u2" (5.1). */
static double grid_coord(GLint i, int n, double u1, double u2)
{
    if (n <= 0)
        return u1;
    return i == n ? u2 : i * ((u2 - u1) / n) + u1;
}

void cs_geom_eval_point(struct cs_context *c, struct cs_geom *g, int dim, GLint i, GLint j)
{
    struct cs_geom_eval *e = eval_state(c, g, dim);
    double u = grid_coord(i, e->grid_n[0], e->grid[0], e->grid[1]);
    double v = dim == 2 ? grid_coord(j, e->grid_n[1], e->grid[2], e->grid[3]) : 0.0;
    cs_geom_eval_coord(c, g, dim, u, v);
}

/* ---------------------------------------------------------------------------------------- */
/* Meshes: "EvalMesh2(FILL, p1, p2, q1, q2) is equivalent to
 *     for i = q1 to q2 − 1 step 1.0
 *         Begin(QUAD_STRIP);
 *         for j = p1 to p2 step 1.0
 *             EvalCoord2(j·∆u + u1, i·∆v + v1);
 *             EvalCoord2(j·∆u + u1, (i + 1)·∆v + v1);
 *         End();"
 * and LINE to LINE_STRIPs along u for i = q1..q2, then along v for j = p1..p2; POINT to one
 * Begin(POINTS) over i = q1..q2, j = p1..p2; EvalMesh1 to one Begin(POINTS or LINE_STRIP) over
 * i = p1..p2 (5.1).  The grid coordinates are i·∆u + u1 in double, and exactly u2 at i = n
 * (Mesa accumulates u += ∆u in float instead, which misses u2 by an ulp or two for most n). */

struct mesh {
    struct cs_context *c;
    struct cs_geom *g;
    struct cs_geom_eval *e;
    enum cs_geom_plan plan;
    struct cs_emu_vertex *grid;    /* every grid point's vertex, evaluated once (or NULL) */
    GLint p1, q1, nu;
    unsigned attrs;
};

static void mesh_begin(struct mesh *m, GLenum prim)
{
    m->g->next_source = CS_SOURCE_EVAL;
    cs_geom_begin(m->c, m->g, prim, m->plan, false);
    m->plan = m->g->emulate ? CS_PLAN_EMULATE : CS_PLAN_DIRECT;
    m->g->attrs |= m->attrs;
}

static void mesh_end(struct mesh *m)
{
    cs_geom_end(m->c, m->g);
    m->g->cur_valid = true;              /* nothing can change them before the next strip */
}

static void mesh_point(struct mesh *m, GLint i, GLint j)
{
    if (m->grid) {
        struct cs_emu_vertex *x = cs_geom_reserve(m->g, 1);
        if (x)
            *x = m->grid[(size_t)(j - m->q1) * (size_t)m->nu + (size_t)(i - m->p1)];
        return;
    }
    const struct cs_geom_eval *e = m->e;
    double u = grid_coord(i, e->grid_n[0], e->grid[0], e->grid[1]);
    double v = grid_coord(j, e->grid_n[1], e->grid[2], e->grid[3]);
    cs_geom_eval_coord(m->c, m->g, 2, u, v);
}

/* One map over the grid u[nu] × v[nv] (normalized to the map's own domain), into out. */
static bool map_grid(const struct cs_geom_map *m, const double *u, int nu, const double *v, int nv,
                     double *out, double *du, double *dv)
{
    double *su = malloc(sizeof(double) * (size_t)(nu + nv));
    if (!su)
        return false;
    double *sv = su + nu;
    for (int i = 0; i < nu; i++)
        su[i] = normalize(u[i], m->dom[0], m->dom[1]);
    for (int j = 0; j < nv; j++)
        sv[j] = normalize(v[j], m->dom[2], m->dom[3]);
    bool ok = cs_bezier2_grid(m->coef, m->order[0], m->order[1], m->k, su, nu, sv, nv, out, du, dv);
    free(su);
    return ok;
}

/* Every point of the mesh evaluated once (a strip of the spec's sequence visits each twice),
 * with the tensor product summed once per row.  Leaves m->grid NULL (the points are then
 * evaluated one by one) when memory is short. */
static void mesh_grid(struct mesh *m, GLint p1, GLint p2, GLint q1, GLint q2)
{
    const struct cs_geom_eval *e = m->e;
    int nu = p2 - p1 + 1, nv = q2 - q1 + 1;
    if (nu <= 0 || nv <= 0 || (size_t)nu * (size_t)nv > ((size_t)1 << 22))
        return;
    size_t n = (size_t)nu * (size_t)nv;
    double *u = malloc(sizeof(double) * ((size_t)(nu + nv) + n * 28));
    struct cs_emu_vertex *grid = malloc(sizeof *grid * n);
    if (!u || !grid) {
        free(u);
        free(grid);
        return;
    }
    double *v = u + nu, *col = v + nv, *nrm = col + 4 * n, *tex = nrm + 3 * n, *pos = tex + 4 * n;
    double *du = pos + 4 * n, *dv = du + 4 * n;
    bool an = e->auto_normal, ok = true;
    for (int i = 0; i < nu; i++)
        u[i] = grid_coord(p1 + i, e->grid_n[0], e->grid[0], e->grid[1]);
    for (int j = 0; j < nv; j++)
        v[j] = grid_coord(q1 + j, e->grid_n[1], e->grid[2], e->grid[3]);
    ok = ok && (!e->has_color || map_grid(&e->color, u, nu, v, nv, col, NULL, NULL));
    ok = ok && (!e->has_normal || map_grid(&e->normal, u, nu, v, nv, nrm, NULL, NULL));
    ok = ok && (!e->has_tex || map_grid(&e->tex, u, nu, v, nv, tex, NULL, NULL));
    ok = ok && map_grid(&e->vertex, u, nu, v, nv, pos, an ? du : NULL, an ? dv : NULL);
    for (size_t k = 0; ok && k < n; k++) {
        int kv = e->vertex.k;
        m->attrs |= eval_vertex(m->g, e, 2, e->has_color ? col + 4 * k : NULL,
                                e->has_normal ? nrm + 3 * k : NULL,
                                e->has_tex ? tex + (size_t)e->tex.k * k : NULL, pos + (size_t)kv * k,
                                an ? du + (size_t)kv * k : NULL, an ? dv + (size_t)kv * k : NULL,
                                &grid[k]);
    }
    free(u);
    if (!ok) {
        free(grid);
        return;
    }
    m->grid = grid;
    m->p1 = p1;
    m->q1 = q1;
    m->nu = nu;
}

/* The quadrilaterals of a quad strip are polygons, which an implementation may split into
 * triangles along either diagonal ("the GL may decompose ... into triangles", 2.6.1, 3.5.1).
 * The same vertices as a TRIANGLE_STRIP are one such split, and the host's own: so filled,
 * smooth-shaded quads go as a triangle strip (identical to the host's glEvalMesh2 on Mesa,
 * which draws TRIANGLE_STRIPs).  Where a triangle strip would be visibly different from the
 * spec's QUAD_STRIP (polygon mode LINE or POINT draws the diagonal; flat shading takes another
 * provoking vertex), the QUAD_STRIP is kept.  (Mesa itself draws the diagonals there.) */
static GLenum fill_strip(struct cs_context *c)
{
    GLint mode[2] = { GL_FILL, GL_FILL }, shade = GL_SMOOTH;
    c->host->glGetIntegerv(GL_POLYGON_MODE, mode);
    c->host->glGetIntegerv(GL_SHADE_MODEL, &shade);
    return mode[0] == GL_FILL && mode[1] == GL_FILL && shade == GL_SMOOTH ? GL_TRIANGLE_STRIP
                                                                          : GL_QUAD_STRIP;
}

/* Filled and smooth: the rows' triangle strips as one strip, each row joined to the next by
 * repeating the row's last vertex and the next row's first.  The four triangles so added have
 * two equal vertices: no area, no fragments in polygon mode FILL (the only mode this is used
 * in), and each row still starts at an even position, so every real triangle keeps its vertex
 * order, winding and pixels.  One draw instead of one per row: the layer's per-draw work (plan,
 * host set-up, one host draw per face) is paid once per mesh. */
static void mesh2_strip(struct mesh *m, GLint p1, GLint p2, GLint q1, GLint q2)
{
    mesh_begin(m, GL_TRIANGLE_STRIP);
    for (GLint i = q1; i < q2; i++) {
        if (i > q1) {
            mesh_point(m, p2, i);          /* the previous row's last vertex, again */
            mesh_point(m, p1, i);          /* this row's first vertex, twice */
        }
        for (GLint j = p1; j <= p2; j++) {
            mesh_point(m, j, i);
            mesh_point(m, j, i + 1);
        }
    }
    mesh_end(m);
}

static void mesh2(struct mesh *m, GLenum mode, GLint p1, GLint p2, GLint q1, GLint q2)
{
    if (mode == GL_FILL) {
        GLenum strip = q1 < q2 ? fill_strip(m->c) : GL_QUAD_STRIP;
        GLint render = GL_RENDER;         /* feedback would report the joins' triangles */
        m->c->host->glGetIntegerv(GL_RENDER_MODE, &render);
        if (strip == GL_TRIANGLE_STRIP && render == GL_RENDER) {
            mesh2_strip(m, p1, p2, q1, q2);
            return;
        }
        for (GLint i = q1; i < q2; i++) {
            mesh_begin(m, strip);
            for (GLint j = p1; j <= p2; j++) {
                mesh_point(m, j, i);
                mesh_point(m, j, i + 1);
            }
            mesh_end(m);
        }
    } else if (mode == GL_LINE) {
        for (GLint i = q1; i <= q2; i++) {
            mesh_begin(m, GL_LINE_STRIP);
            for (GLint j = p1; j <= p2; j++)
                mesh_point(m, j, i);
            mesh_end(m);
        }
        for (GLint i = p1; i <= p2; i++) {
            mesh_begin(m, GL_LINE_STRIP);
            for (GLint j = q1; j <= q2; j++)
                mesh_point(m, i, j);
            mesh_end(m);
        }
    } else {
        mesh_begin(m, GL_POINTS);
        for (GLint i = q1; i <= q2; i++)
            for (GLint j = p1; j <= p2; j++)
                mesh_point(m, j, i);
        mesh_end(m);
    }
}

static void mesh1(struct mesh *m, GLenum mode, GLint p1, GLint p2)
{
    const struct cs_geom_eval *e = m->e;
    mesh_begin(m, mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
    for (GLint i = p1; i <= p2; i++)
        cs_geom_eval_coord(m->c, m->g, 1, grid_coord(i, e->grid_n[0], e->grid[0], e->grid[1]), 0.0);
    mesh_end(m);
}

static bool mesh_mode_ok(int dim, GLenum mode)
{
    return mode == GL_POINT || mode == GL_LINE || (dim == 2 && mode == GL_FILL);
}

void cs_geom_eval_mesh(struct cs_context *c, struct cs_geom *g, int dim, GLenum mode,
                       const GLint range[4], enum cs_geom_plan plan)
{
    if (!mesh_mode_ok(dim, mode)) {
        cs_set_error(c, GL_INVALID_ENUM, dim == 1 ? "glEvalMesh1(mode)" : "glEvalMesh2(mode)");
        return;
    }
    struct mesh m = { c, g, eval_state(c, g, dim), plan, NULL, 0, 0, 0, 0 };
    if (m.e->has_vertex) {
        g->eval_hold = true;
        if (dim == 1) {
            mesh1(&m, mode, range[0], range[1]);
        } else {
            if (!g->cur_valid) {             /* the grid's vertices carry the current values */
                cs_geom_query_current(c, g, &g->cur);
                g->cur_valid = true;
            }
            mesh_grid(&m, range[0], range[1], range[2], range[3]);
            mesh2(&m, mode, range[0], range[1], range[2], range[3]);
            free(m.grid);
        }
        g->eval_hold = false;
    }
    cs_geom_eval_invalidate(g);
    g->cur_valid = false;
    g->next_plan = m.plan;
}

/* ---------------------------------------------------------------------------------------- */
/* Hooks */

#define HOOK_CTX struct cs_context *c = cs_ctx(); struct cs_geom *g = cs_geom(c)

/* EvalCoord/EvalPoint: in a capture they make a vertex; while compiling they are recorded (and
 * compiled by the host as they are: they are evaluated when the list is called). */
static bool eval_op(struct cs_context *c, struct cs_geom *g, const struct cs_gop *op)
{
    if (g->rec) {
        cs_geom_rec_op(c, g, op);
        return true;
    }
    if (g->in_begin != GB_CAPTURE)
        return true;
    cs_geom_apply(c, g, op);
    return false;
}

static void GLAPIENTRY h_glEvalCoord1d(GLdouble u)
{
    HOOK_CTX;
    if (eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL1, .d = { u, 0 } }))
        c->host->glEvalCoord1d(u);
}
static void GLAPIENTRY h_glEvalCoord1f(GLfloat u)
{
    HOOK_CTX;
    if (eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL1, .d = { u, 0 } }))
        c->host->glEvalCoord1f(u);
}
static void GLAPIENTRY h_glEvalCoord1dv(const GLdouble *u)
{
    HOOK_CTX;
    if (u && eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL1, .d = { u[0], 0 } }))
        c->host->glEvalCoord1dv(u);
}
static void GLAPIENTRY h_glEvalCoord1fv(const GLfloat *u)
{
    HOOK_CTX;
    if (u && eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL1, .d = { u[0], 0 } }))
        c->host->glEvalCoord1fv(u);
}
static void GLAPIENTRY h_glEvalCoord2d(GLdouble u, GLdouble v)
{
    HOOK_CTX;
    if (eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL2, .d = { u, v } }))
        c->host->glEvalCoord2d(u, v);
}
static void GLAPIENTRY h_glEvalCoord2f(GLfloat u, GLfloat v)
{
    HOOK_CTX;
    if (eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL2, .d = { u, v } }))
        c->host->glEvalCoord2f(u, v);
}
static void GLAPIENTRY h_glEvalCoord2dv(const GLdouble *u)
{
    HOOK_CTX;
    if (u && eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL2, .d = { u[0], u[1] } }))
        c->host->glEvalCoord2dv(u);
}
static void GLAPIENTRY h_glEvalCoord2fv(const GLfloat *u)
{
    HOOK_CTX;
    if (u && eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVAL2, .d = { u[0], u[1] } }))
        c->host->glEvalCoord2fv(u);
}
static void GLAPIENTRY h_glEvalPoint1(GLint i)
{
    HOOK_CTX;
    if (eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVALPOINT1, .i = { i } }))
        c->host->glEvalPoint1(i);
}
static void GLAPIENTRY h_glEvalPoint2(GLint i, GLint j)
{
    HOOK_CTX;
    if (eval_op(c, g, &(struct cs_gop){ .kind = GOP_EVALPOINT2, .i = { i, j } }))
        c->host->glEvalPoint2(i, j);
}

struct mesh_call { int dim; GLenum mode; GLint r[4]; };

static void mesh_forward(struct cs_context *c, const void *args)
{
    const struct mesh_call *m = args;
    if (m->dim == 1)
        c->host->glEvalMesh1(m->mode, m->r[0], m->r[1]);
    else
        c->host->glEvalMesh2(m->mode, m->r[0], m->r[1], m->r[2], m->r[3]);
}

static void eval_mesh(const struct mesh_call *m)
{
    HOOK_CTX;
    if (g->rec) {
        struct cs_gop op = { .kind = m->dim == 1 ? GOP_EVALMESH1 : GOP_EVALMESH2, .a = m->mode,
                             .i = { m->r[0], m->r[1], m->r[2], m->r[3] } };
        if (mesh_mode_ok(m->dim, m->mode))
            cs_geom_rec_draw(c, g, &op, 1, mesh_forward, m);
        else
            mesh_forward(c, m);
        return;
    }
    if (g->in_begin == GB_CAPTURE) {
        cs_set_error(c, GL_INVALID_OPERATION, m->dim == 1 ? "glEvalMesh1" : "glEvalMesh2");
        return;
    }
    if (g->in_begin == GB_HOST || !mesh_mode_ok(m->dim, m->mode) ||
        !cs_emu_plan_build(c, &g->plan)) {
        mesh_forward(c, m);
        return;
    }
    cs_geom_eval_mesh(c, g, m->dim, m->mode, m->r, CS_PLAN_EMULATE);
}

static void GLAPIENTRY h_glEvalMesh1(GLenum mode, GLint i1, GLint i2)
{
    eval_mesh(&(struct mesh_call){ 1, mode, { i1, i2, 0, 0 } });
}
static void GLAPIENTRY h_glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2)
{
    eval_mesh(&(struct mesh_call){ 2, mode, { i1, i2, j1, j2 } });
}

void cs_geom_eval_install(struct cs_context *c, struct cs_dispatch *d)
{
    const struct cs_host *h = c->host;
    struct cs_geom *g = cs_geom(c);
    if (h->glEvalMesh1)
        d->glEvalMesh1 = h_glEvalMesh1;
    if (h->glEvalMesh2)
        d->glEvalMesh2 = h_glEvalMesh2;
#define SLOT(name) do { if (h->name) cs_geom_add_slot(g, offsetof(struct cs_dispatch, name), \
                                                       (void *)h_##name); } while (0)
    SLOT(glEvalCoord1d);
    SLOT(glEvalCoord1f);
    SLOT(glEvalCoord1dv);
    SLOT(glEvalCoord1fv);
    SLOT(glEvalCoord2d);
    SLOT(glEvalCoord2f);
    SLOT(glEvalCoord2dv);
    SLOT(glEvalCoord2fv);
    SLOT(glEvalPoint1);
    SLOT(glEvalPoint2);
#undef SLOT
}
