/* SPDX-License-Identifier: MIT */
/** \file dt_draw.c — the geometry ops: immediate mode in every attribute form, spheres of quad
 * strips, glRect, client vertex arrays (DrawArrays, DrawElements, DrawRangeElements,
 * ArrayElement, MultiDrawArrays, InterleavedArrays), and calls that are illegal inside
 * glBegin/glEnd.
 *
 * Array contents come from the op's own seed (dt_rng), so an op line stands alone: removing
 * other ops (shrinking) never changes what it draws.  Client state is set up and torn down
 * inside the op; only what the program last drew changes.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "dt_internal.h"

#include <GL/glext.h>
#include <math.h>
#include <string.h>

/* ---- immediate mode: FORM words such as N3f+T4f+C4ub+M4fv1+V3f ---- */

struct word { char letter; int count; char type[4]; int unit; };

static int parse_form(const char *form, struct word *w, int max)
{
    int n = 0;
    char buf[40];
    snprintf(buf, sizeof buf, "%s", form);
    for (char *save = NULL, *t = strtok_r(buf, "+", &save); t && n < max;
         t = strtok_r(NULL, "+", &save)) {
        size_t len = strlen(t);
        if (len < 3 || t[1] < '1' || t[1] > '4')
            continue;
        w[n].letter = t[0];
        w[n].count = t[1] - '0';
        w[n].unit = 0;
        if (t[0] == 'M' && t[len - 1] >= '0' && t[len - 1] <= '7')
            w[n].unit = t[--len] - '0';
        snprintf(w[n].type, sizeof w[n].type, "%.*s", (int)(len - 2), t + 2);
        n++;
    }
    return n;
}

static void emit_word(const struct word *w, const double *v, int mask)
{
    GLfloat f[4] = { (GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3] };
    int fv = !strcmp(w->type, "fv"), d = !strcmp(w->type, "d");
    GLenum unit = GL_TEXTURE0 + (GLenum)w->unit;
    switch (w->letter) {
    case 'V':
        if (w->count == 2) glVertex2f(f[0], f[1]);
        else if (w->count == 4) glVertex4f(f[0], f[1], f[2], f[3]);
        else if (d) glVertex3d(v[0], v[1], v[2]);
        else if (fv) glVertex3fv(f);
        else glVertex3f(f[0], f[1], f[2]);
        break;
    case 'N':
        if (fv) glNormal3fv(f); else glNormal3f(f[0], f[1], f[2]);
        break;
    case 'T':
        if (w->count == 2) glTexCoord2f(f[0], f[1]);
        else if (w->count == 3 && fv) glTexCoord3fv(f);
        else if (w->count == 3) glTexCoord3f(f[0], f[1], f[2]);
        else if (d) glTexCoord4d(v[0], v[1], v[2], v[3]);
        else glTexCoord4f(f[0], f[1], f[2], f[3]);
        break;
    case 'C':
        if (mask) glColor4f(0, 0, 0, 1);    /* the mask's colour (dt_exec_reset) */
        else if (!strcmp(w->type, "ub"))
            glColor4ub((GLubyte)(255 * v[0]), (GLubyte)(255 * v[1]), (GLubyte)(255 * v[2]),
                       (GLubyte)(255 * v[3]));
        else if (w->count == 3) glColor3f(f[0], f[1], f[2]);
        else glColor4f(f[0], f[1], f[2], f[3]);
        break;
    case 'M':
        if (w->count == 3) glMultiTexCoord3f(unit, f[0], f[1], f[2]);
        else if (fv) glMultiTexCoord4fv(unit, f);
        else glMultiTexCoord4f(unit, f[0], f[1], f[2], f[3]);
        break;
    default:
        break;
    }
}

/* --flush-ends (the D17 rule, README): a glFlush after the block.  GL 1.3 5.5: Flush changes no
 * GL state and no pixel; 5.4: it is not compiled into a display list but executed at once, so
 * inside a list being compiled it separates nothing.  llvmpipe merges consecutive glBegin/glEnd
 * blocks of one mode into one draw, and a flush ends the merge. */
static void end_block(const struct xstate *x)
{
    glEnd();
    if (x->o->flush_ends)
        glFlush();
}

/* GL 1.3 2.7: "Invoking a Vertex command outside of a Begin/End pair results in undefined
 * behavior", and a glBegin with a mode that is no primitive (INVALID_ENUM, 2.5) begins none.  So
 * such a Prim (or ArrayElement blocks) sends its current values but no vertex: what a host
 * does with a vertex outside a primitive is no test of it. */
static int primitive_mode(GLenum mode)
{
    return mode <= GL_POLYGON;
}

/* --whole-prims (the D25 rule, README): how many of a draw's n vertices make whole
 * primitives.  GL 1.3 2.6.1: of independent lines "the final vertex is ignored" when n is odd,
 * of triangles and quads "the final one or two" ("one, two, or three") vertices; so the draw
 * without them is the same command.  Mesa compiles consecutive such draws into a display list
 * as one primitive, in which the ignored vertices begin the next draw's primitives. */
static int whole_prims(const struct xstate *x, GLenum mode, int n)
{
    int per = mode == GL_LINES ? 2 : mode == GL_TRIANGLES ? 3 : mode == GL_QUADS ? 4 : 1;
    return x->o->whole_prims ? n - n % per : n;
}

void dt_x_prim(const struct dt_op *op, struct xstate *x)
{
    struct word w[8];
    int nw = parse_form(op->s[1], w, 8), nv = I(op, 2), k = 3;
    int vertices = primitive_mode(E(op, 0)), whole = whole_prims(x, E(op, 0), nv);
    glBegin(E(op, 0));
    for (int v = 0; v < nv; v++) {
        for (int j = 0; j < nw; j++) {
            double vals[4] = { 0, 0, 0, 1 };
            for (int c = 0; c < w[j].count && k < op->n; c++)
                vals[c] = op->f[k++];
            /* an ignored vertex's attributes stay: they set the current values (2.7) */
            if ((vertices && v < whole) || w[j].letter != 'V')
                emit_word(&w[j], vals, x->o->mask);
        }
    }
    end_block(x);
}

/* ---- a sphere of quad strips: Sphere cx cy cz radius slices stacks FLAGS (N, T, C) ---- */

void dt_x_sphere(const struct dt_op *op, struct xstate *x)
{
    const char *flags = op->s[6];
    int slices = I(op, 4), stacks = I(op, 5);
    int tex = strchr(flags, 'T') != NULL, col = strchr(flags, 'C') && !x->o->mask;
    slices = slices < 3 ? 3 : slices > 24 ? 24 : slices;
    stacks = stacks < 2 ? 2 : stacks > 16 ? 16 : stacks;
    for (int i = 0; i < stacks; i++) {
        glBegin(GL_QUAD_STRIP);
        for (int j = 0; j <= slices; j++) {
            for (int k = 0; k < 2; k++) {
                double lat = M_PI * ((double)(i + k) / stacks - 0.5);
                double lon = 2 * M_PI * j / slices;
                GLfloat n[3] = { (GLfloat)(cos(lat) * sin(lon)), (GLfloat)sin(lat),
                                 (GLfloat)(cos(lat) * cos(lon)) };
                glNormal3fv(n);
                if (tex)
                    glTexCoord3fv(n);
                if (col)
                    glColor3f(fabsf(n[0]), fabsf(n[1]), fabsf(n[2]));
                glVertex3f((GLfloat)(op->f[0] + op->f[3] * n[0]),
                           (GLfloat)(op->f[1] + op->f[3] * n[1]),
                           (GLfloat)(op->f[2] + op->f[3] * n[2]));
            }
        }
        end_block(x);
    }
}

void dt_x_rect(const struct dt_op *op, struct xstate *x)
{
    glRectf((GLfloat)op->f[0], (GLfloat)op->f[1], (GLfloat)op->f[2], (GLfloat)op->f[3]);
    if (x->o->flush_ends)
        glFlush();
}

/* ---- client vertex arrays: Arrays KIND MODE COUNT ATTRS SEED [convex] ---- */

#define NV 32

struct arrays {
    GLfloat pos[NV][3], nrm[NV][3], tc[NV][4], col[NV][4], tc1[NV][4];
    GLfloat inter[NV][15];                              /* T4F_C4F_N3F_V4F */
    GLushort idx[64];
};

/* `Arrays ... SEED convex` (generator 2): positions whose quads and polygons are planar and
 * convex in the window (GL 1.3 2.6.1: only those are "guaranteed to be drawn correctly"),
 * from a stream of their own, so that every other array is the one without the word.
 * GL_QUADS: each aligned group of four vertices a quad (DrawArrays, MultiDrawArrays, whose
 * lists start at 0 and 4, and Interleaved draw those groups), and the element indices of quad
 * k are a group's four in order; GL_QUAD_STRIP: the vertices a strip of trapezoids, the
 * indices 0, 1, 2, ...; GL_POLYGON: one polygon of all the vertices (a run of them in order, as
 * MultiDrawArrays draws, is convex too), the indices 0, 1, 2, ....  Other modes: unchanged. */
static void convex_arrays(struct arrays *a, unsigned seed, GLenum mode)
{
    struct dt_rng r = { seed * 0xD1B54A32D192ED03ull + 11 };
    double p[NV][4];
    if (mode == GL_QUADS) {
        for (int v = 0; v < NV; v += 4)
            dt_convex_polygon(&r, 4, 0, 0, 0.0, p + v);
        for (int k = 0; k < 64; k += 4) {
            int group = dt_below(&r, NV / 4);
            for (int c = 0; c < 4; c++)
                a->idx[k + c] = (GLushort)(4 * group + c);
        }
    } else if (mode == GL_QUAD_STRIP || mode == GL_POLYGON) {
        if (mode == GL_QUAD_STRIP)
            dt_convex_strip(&r, NV, 0, 0, 0.0, p);
        else
            dt_convex_polygon(&r, NV, 0, 0, 0.0, p);
        for (int k = 0; k < 64; k++)
            a->idx[k] = (GLushort)(k % NV);
    } else {
        return;
    }
    for (int v = 0; v < NV; v++)
        for (int c = 0; c < 3; c++)
            a->pos[v][c] = (GLfloat)p[v][c];
}

static void fill_arrays(struct arrays *a, unsigned seed, int mask, int convex, GLenum mode)
{
    struct dt_rng r = { seed * 0x9E3779B97F4A7C15ull + 7 };
    for (int v = 0; v < NV; v++) {
        for (int c = 0; c < 3; c++) {
            a->pos[v][c] = (GLfloat)dt_range(&r, -1, 1);
            a->nrm[v][c] = (GLfloat)dt_range(&r, -1, 1);
        }
        for (int c = 0; c < 4; c++) {
            a->tc[v][c] = (GLfloat)(c == 3 ? dt_range(&r, 0.5, 2) : dt_range(&r, -1, 1));
            a->tc1[v][c] = (GLfloat)(c == 3 ? dt_range(&r, 0.5, 2) : dt_range(&r, -1, 1));
            a->col[v][c] = (GLfloat)dt_unit(&r);     /* drawn first: the mask keeps the geometry */
            if (mask)
                a->col[v][c] = c == 3 ? 1.0f : 0.0f;
        }
    }
    for (int k = 0; k < 64; k++)
        a->idx[k] = (GLushort)dt_below(&r, NV);
    if (convex)
        convex_arrays(a, seed, mode);
    for (int v = 0; v < NV; v++) {
        memcpy(&a->inter[v][0], a->tc[v], 4 * sizeof(GLfloat));
        memcpy(&a->inter[v][4], a->col[v], 4 * sizeof(GLfloat));
        memcpy(&a->inter[v][8], a->nrm[v], 3 * sizeof(GLfloat));
        memcpy(&a->inter[v][11], a->pos[v], 3 * sizeof(GLfloat));
        a->inter[v][14] = 1.0f;
    }
}

static void enable_arrays(const struct arrays *a, const char *attrs)
{
    if (strchr(attrs, 'V'))
        glEnableClientState(GL_VERTEX_ARRAY), glVertexPointer(3, GL_FLOAT, 0, a->pos);
    if (strchr(attrs, 'N'))
        glEnableClientState(GL_NORMAL_ARRAY), glNormalPointer(GL_FLOAT, 0, a->nrm);
    if (strchr(attrs, 'C'))
        glEnableClientState(GL_COLOR_ARRAY), glColorPointer(4, GL_FLOAT, 0, a->col);
    if (strchr(attrs, 'T')) {
        glClientActiveTexture(GL_TEXTURE0);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(4, GL_FLOAT, 0, a->tc);
    }
    if (strchr(attrs, '1')) {
        glClientActiveTexture(GL_TEXTURE1);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(4, GL_FLOAT, 0, a->tc1);
    }
}

static void disable_arrays(GLint client_unit)
{
    for (GLenum u = GL_TEXTURE0; u <= GL_TEXTURE1; u++) {
        glClientActiveTexture(u);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glClientActiveTexture((GLenum)client_unit);
}

/* OpenGL 1.3, 2.8: the effect of DrawArrays is that of "Begin(mode); for (i=0; i < count ; i++)
 * ArrayElement(first+ i); End(); with one exception: the current normal coordinates, color,
 * color index, edge flag, and texture coordinates are each indeterminate after the execution
 * of DrawArrays, if the corresponding array is enabled.  Current values corresponding to
 * disabled arrays are not modified by the execution of DrawArrays."  DrawElements has the same
 * exception, DrawRangeElements "is a restricted form of DrawElements", MultiDrawArrays behaves
 * as DrawArrays per list; ArrayElement is the element's Normal, Color and TexCoord commands, so
 * what it sets is determinate.
 *
 * Mesa leaves the current colour at the array's last element when it compiles a DrawElements
 * with COMPILE_AND_EXECUTE (and keeps the previous one otherwise); cubeshim may do either.  A
 * later draw taking its colour, normal or texture coordinates from the current value would
 * compare two answers the spec both allows (difftest-clip's seed 205).  So an Arrays op ends
 * the way a careful program does: each value its draw left indeterminate is set back to what
 * it was before the draw.  While a list is being compiled, only the active unit's texture
 * coordinates can be read (reading another's would compile an ActiveTexture into the list), so
 * the other unit's are set to the starting direction (dt_exec_reset) instead.  Either way
 * every later op sees a value the sequence defines, and the op stays self-contained (a shrunk
 * sequence keeps the rule). */
struct current { GLfloat c[4], n[3], t[2][4]; };

static void save_current(struct current *s)
{
    static const GLfloat dir[4] = { 0.31f, -0.47f, 0.83f, 1.0f };
    GLint list = 0, active = GL_TEXTURE0;
    glGetIntegerv(GL_LIST_INDEX, &list);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glGetFloatv(GL_CURRENT_COLOR, s->c);
    glGetFloatv(GL_CURRENT_NORMAL, s->n);
    for (GLenum u = 0; u < 2; u++) {
        memcpy(s->t[u], dir, sizeof dir);
        if ((GLenum)active == GL_TEXTURE0 + u) {
            glGetFloatv(GL_CURRENT_TEXTURE_COORDS, s->t[u]);
        } else if (!list) {
            glActiveTexture(GL_TEXTURE0 + u);
            glGetFloatv(GL_CURRENT_TEXTURE_COORDS, s->t[u]);
            glActiveTexture((GLenum)active);
        }
    }
}

/* The current values the arrays in ATTRS (C, N, T = unit 0, 1 = unit 1) left indeterminate. */
static void restore_current(const struct current *s, const char *attrs)
{
    if (strchr(attrs, 'C'))
        glColor4fv(s->c);
    if (strchr(attrs, 'N'))
        glNormal3fv(s->n);
    if (strchr(attrs, 'T'))
        glMultiTexCoord4fv(GL_TEXTURE0, s->t[0]);
    if (strchr(attrs, '1'))
        glMultiTexCoord4fv(GL_TEXTURE1, s->t[1]);
}

/* An Arrays op's vertex count, within the arrays; whether it asks for `convex` positions. */
static GLsizei arrays_count(const struct dt_op *op)
{
    return I(op, 2) < 1 ? 1 : I(op, 2) > NV - 4 ? NV - 4 : I(op, 2);
}

static int arrays_convex(const struct dt_op *op)
{
    return op->n > 5 && !strcmp(op->s[5], "convex");
}

void dt_x_arrays(const struct dt_op *op, struct xstate *x)
{
    static struct arrays a;
    const char *kind = op->s[0], *attrs = op->s[3];
    GLenum mode = E(op, 1);
    GLsizei count = arrays_count(op);
    GLint client_unit = GL_TEXTURE0;
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &client_unit);
    fill_arrays(&a, U(op, 4), x->o->mask, arrays_convex(op), mode);
    struct current before;
    save_current(&before);
    if (!strcmp(kind, "Interleaved")) {
        glClientActiveTexture(GL_TEXTURE0);
        glInterleavedArrays(GL_T4F_C4F_N3F_V4F, 0, a.inter);
        if (x->o->mask)
            glDisableClientState(GL_COLOR_ARRAY);
        glDrawArrays(mode, 0, whole_prims(x, mode, count));
        restore_current(&before, x->o->mask ? "NT" : "CNT");
    } else {
        enable_arrays(&a, attrs);
        if (!strcmp(kind, "DrawArrays")) {
            glDrawArrays(mode, 0, whole_prims(x, mode, count));
        } else if (!strcmp(kind, "DrawElements")) {
            glDrawElements(mode, whole_prims(x, mode, count), GL_UNSIGNED_SHORT, a.idx);
        } else if (!strcmp(kind, "DrawRangeElements")) {
            glDrawRangeElements(mode, 0, NV - 1, whole_prims(x, mode, count), GL_UNSIGNED_SHORT,
                                a.idx);
        } else if (!strcmp(kind, "ArrayElement")) {
            glBegin(mode);
            for (GLsizei k = 0; primitive_mode(mode) && k < count; k++)
                glArrayElement(a.idx[k]);
            end_block(x);
        } else {                                        /* MultiDrawArrays */
            GLint first[2] = { 0, 4 };
            GLsizei counts[2] = { whole_prims(x, mode, count / 2),
                                  whole_prims(x, mode, count - count / 2) };
            glMultiDrawArrays(mode, first, counts, 2);
        }
        if (strcmp(kind, "ArrayElement") != 0)
            restore_current(&before, attrs);
    }
    disable_arrays(client_unit);
}

/* ---- a call the spec forbids between Begin and End (INVALID_OPERATION, no effect) ---- */

void dt_x_bad_in_begin(const struct dt_op *op, struct xstate *x)
{
    const char *which = op->s[0];
    GLint v[4] = { 0x5A5A5A5A, 0x5A5A5A5A, 0x5A5A5A5A, 0x5A5A5A5A };
    static const GLubyte texel[4] = { 255, 0, 0, 255 };
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(-0.9f, -0.9f, 0);
    if (!strcmp(which, "BindTexture")) glBindTexture(GL_TEXTURE_CUBE_MAP, 1);
    else if (!strcmp(which, "TexImage2D"))
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 1, 1, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, texel);
    else if (!strcmp(which, "Enable")) glEnable(GL_TEXTURE_CUBE_MAP);
    else if (!strcmp(which, "TexGeni")) glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    else if (!strcmp(which, "GetIntegerv")) glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, v);
    else if (!strcmp(which, "TexParameteri"))
        glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    else if (!strcmp(which, "ActiveTexture")) glActiveTexture(GL_TEXTURE1);
    else if (!strcmp(which, "MatrixMode")) glMatrixMode(GL_TEXTURE);
    else if (!strcmp(which, "NewList")) glNewList(5, GL_COMPILE);
    glVertex3f(0.9f, -0.9f, 0);
    glVertex3f(0.0f, 0.9f, 0);
    end_block(x);
    res_ints(x->res, "v", v, 4);
}

/* ---- --hulls (the D26 rule, README): quads and polygons not convex in the window ---- */

/* The positions a Prim or Arrays op draws, in the order the GL takes them (up to max); 0 for
 * other ops and for MultiDrawArrays (two draws). */
static int op_positions(const struct dt_op *op, double (*pos)[4], int max, GLenum *mode)
{
    int n = 0;
    if (!strcmp(op->name, "Prim")) {
        struct word w[8];
        int nw = parse_form(op->s[1], w, 8), nv = I(op, 2), k = 3;
        *mode = E(op, 0);
        for (int v = 0; v < nv; v++)
            for (int j = 0; j < nw; j++) {
                double vals[4] = { 0, 0, 0, 1 };
                for (int c = 0; c < w[j].count && k < op->n; c++)
                    vals[c] = op->f[k++];
                if (w[j].letter == 'V' && n < max)
                    memcpy(pos[n++], vals, sizeof vals);
            }
        return n;
    }
    if (strcmp(op->name, "Arrays") != 0 || !strcmp(op->s[0], "MultiDrawArrays"))
        return 0;
    static struct arrays a;
    const char *kind = op->s[0];
    *mode = E(op, 1);
    GLsizei count = arrays_count(op);
    fill_arrays(&a, U(op, 4), 0, arrays_convex(op), *mode);
    int sequential = !strcmp(kind, "DrawArrays") || !strcmp(kind, "Interleaved");
    for (GLsizei k = 0; k < count && n < max; k++, n++) {
        const GLfloat *p = a.pos[sequential ? k : a.idx[k]];
        pos[n][0] = p[0], pos[n][1] = p[1], pos[n][2] = p[2], pos[n][3] = 1;
    }
    return n;
}

void dt_note_hulls(const struct dt_op *op, const struct dt_exec_opts *o, int opno, FILE *out)
{
    double pos[64][4], mv[16], pr[16], win[64][2];
    GLint vp[4];
    GLenum mode = 0;
    int n = op_positions(op, pos, 64, &mode);
    if (o->whole_prims)
        n = whole_prims(&(struct xstate){ .o = o }, mode, n);
    if (mode != GL_QUADS && mode != GL_QUAD_STRIP && mode != GL_POLYGON)
        return;
    while (glGetError() != GL_NO_ERROR) {
    }
    glGetDoublev(GL_MODELVIEW_MATRIX, mv);
    glGetDoublev(GL_PROJECTION_MATRIX, pr);
    glGetIntegerv(GL_VIEWPORT, vp);
    if (glGetError() != GL_NO_ERROR) {      /* (a Begin left open: no matrices to read) */
        while (glGetError() != GL_NO_ERROR) {
        }
        return;
    }
    unsigned char inside[64];
    for (int v = 0; v < n; v++) {
        double e[4], c[4];
        for (int r = 0; r < 4; r++)
            e[r] = mv[r] * pos[v][0] + mv[4 + r] * pos[v][1] + mv[8 + r] * pos[v][2] +
                   mv[12 + r] * pos[v][3];
        for (int r = 0; r < 4; r++)
            c[r] = pr[r] * e[0] + pr[4 + r] * e[1] + pr[8 + r] * e[2] + pr[12 + r] * e[3];
        inside[v] = c[3] > 0;           /* projected: GL 1.3 2.6.1's "projected vertices" */
        if (inside[v]) {
            win[v][0] = vp[0] + (c[0] / c[3] + 1) * 0.5 * vp[2];
            win[v][1] = vp[1] + (c[1] / c[3] + 1) * 0.5 * vp[3];
        }
    }
    /* Each polygon the draw makes (GL 1.3 2.6.1): a quad of every four vertices, a strip's
     * quad 2i, 2i+1, 2i+3, 2i+2, or all the vertices.  "If a specified polygon is nonconvex
     * when projected onto the window, then the rendered polygon need only lie within the
     * convex hull of the projected vertices": one with a vertex at or behind the eye (w <= 0:
     * no projection) is left out. */
    int nq = mode == GL_QUADS ? n / 4 : mode == GL_QUAD_STRIP ? (n >= 4 ? n / 2 - 1 : 0)
                                                             : (n >= 4);
    for (int q = 0; q < nq; q++) {
        int idx[64], m = 0;
        if (mode == GL_QUADS)
            for (int c = 0; c < 4; c++)
                idx[m++] = 4 * q + c;
        else if (mode == GL_QUAD_STRIP) {
            idx[0] = 2 * q, idx[1] = 2 * q + 1, idx[2] = 2 * q + 3, idx[3] = 2 * q + 2;
            m = 4;
        } else
            for (int v = 0; v < n; v++)
                idx[m++] = v;
        int pos_turn = 0, neg_turn = 0, all_in = 1;
        for (int c = 0; c < m; c++)
            all_in &= inside[idx[c]];
        if (!all_in)
            continue;
        for (int c = 0; c < m; c++) {
            const double *a = win[idx[c]], *b = win[idx[(c + 1) % m]], *d = win[idx[(c + 2) % m]];
            double t = (b[0] - a[0]) * (d[1] - b[1]) - (b[1] - a[1]) * (d[0] - b[0]);
            pos_turn |= t > 1e-9;
            neg_turn |= t < -1e-9;
        }
        if (!(pos_turn && neg_turn))
            continue;
        fprintf(out, "N %d HULL", opno);
        for (int c = 0; c < m; c++)
            fprintf(out, " %.6f %.6f", win[idx[c]][0], win[idx[c]][1]);
        fprintf(out, "\n");
    }
}
