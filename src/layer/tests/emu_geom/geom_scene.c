/* SPDX-License-Identifier: MIT */
/** \file geom_scene.c — draw one scene through one source of geometry and write the image.
 *
 *   geom_scene --source immediate|rect|arrays|vbo|eval|lists|toggle|shared|cubelists
 *              --out FILE.png [--size WxH] [--cube reflect|normal] [--no-lists]
 *
 * With --cube, unit 0 has a cube map with REFLECTION_MAP (or NORMAL_MAP) texgen enabled
 * throughout (it takes precedence over the 2D texture the scenes enable there): the same
 * geometry, cube mapped.  `cubelists` compiles lists with the cube map off and calls them with
 * it on, and the other way round.
 * The same program runs on the raw host and under the layer; the images are compared by the
 * test driver (run_geom.py).  Immediate mode uses every glVertex/glNormal/glColor/
 * glSecondaryColor/glTexCoord/glMultiTexCoord/glFogCoord/glEdgeFlag form, every primitive
 * mode, glMaterial between primitives, every glVertexAttrib form (attribute zero as the
 * vertex), and checks that the current values after a glEnd are the last ones given.
 */
#include "geom_scene.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool geom_no_lists;

int gl_version(void)
{
    const char *v = (const char *)glGetString(GL_VERSION);
    int major = 1, minor = 0;
    if (v)
        sscanf(v, "%d.%d", &major, &minor);
    return major * 10 + minor;
}

void sphere_point(int i, int j, int nu, int nv, float p[3], float uv[2])
{
    double th = 2 * M_PI * i / nu, ph = M_PI * j / nv - M_PI / 2;
    p[0] = (float)(cos(ph) * cos(th));
    p[1] = (float)sin(ph);
    p[2] = (float)(cos(ph) * sin(th));
    uv[0] = (float)i / nu;
    uv[1] = (float)j / nv;
}

void sphere_immediate(float radius, int nu, int nv)
{
    for (int j = 0; j < nv; j++) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= nu; i++) {
            for (int k = 1; k >= 0; k--) {
                float p[3], uv[2];
                sphere_point(i, j + k, nu, nv, p, uv);
                glNormal3f(p[0], p[1], p[2]);
                glColor4ub((GLubyte)(128 + 127 * p[0]), (GLubyte)(128 + 127 * p[1]), 200, 255);
                glTexCoord2f(uv[0] * 2, uv[1]);
                glMultiTexCoord2f(GL_TEXTURE1, uv[0], uv[1] * 3);
                glVertex3f(radius * p[0], radius * p[1], radius * p[2]);
            }
        }
        glEnd();
    }
}

/* ---------------------------------------------------------------------------------------- */
/* Every form of every attribute command.  Integer forms get integer values, so that every
 * form can express them; the normalized ones a fraction of their range. */

static void vertex_form(int form, int x, int y)
{
    const GLshort s[4] = { (GLshort)x, (GLshort)y, 0, 1 };
    const GLint i[4] = { x, y, 0, 1 };
    const GLfloat f[4] = { (GLfloat)x, (GLfloat)y, 0, 1 };
    const GLdouble d[4] = { x, y, 0, 1 };
    switch (form % 24) {
    case 0: glVertex2s(s[0], s[1]); break;
    case 1: glVertex2sv(s); break;
    case 2: glVertex2i(i[0], i[1]); break;
    case 3: glVertex2iv(i); break;
    case 4: glVertex2f(f[0], f[1]); break;
    case 5: glVertex2fv(f); break;
    case 6: glVertex2d(d[0], d[1]); break;
    case 7: glVertex2dv(d); break;
    case 8: glVertex3s(s[0], s[1], s[2]); break;
    case 9: glVertex3sv(s); break;
    case 10: glVertex3i(i[0], i[1], i[2]); break;
    case 11: glVertex3iv(i); break;
    case 12: glVertex3f(f[0], f[1], f[2]); break;
    case 13: glVertex3fv(f); break;
    case 14: glVertex3d(d[0], d[1], d[2]); break;
    case 15: glVertex3dv(d); break;
    case 16: glVertex4s(s[0], s[1], s[2], s[3]); break;
    case 17: glVertex4sv(s); break;
    case 18: glVertex4i(i[0], i[1], i[2], i[3]); break;
    case 19: glVertex4iv(i); break;
    case 20: glVertex4f(f[0], f[1], f[2], f[3]); break;
    case 21: glVertex4fv(f); break;
    case 22: glVertex4d(d[0], d[1], d[2], d[3]); break;
    default: glVertex4dv(d); break;
    }
}

/* Colours: form 0..31 (8 types × {3, 3v, 4, 4v}); secondary: 0..15 (8 types × {3, 3v}). */
static void color_form(int form, bool secondary, float r, float g, float b, float a)
{
    const GLbyte cb[4] = { (GLbyte)(r * 127), (GLbyte)(g * 127), (GLbyte)(b * 127), (GLbyte)(a * 127) };
    const GLshort cs[4] = { (GLshort)(r * 32767), (GLshort)(g * 32767), (GLshort)(b * 32767),
                            (GLshort)(a * 32767) };
    const GLint ci[4] = { (GLint)(r * 2147483647.0), (GLint)(g * 2147483647.0),
                          (GLint)(b * 2147483647.0), (GLint)(a * 2147483647.0) };
    const GLfloat cf[4] = { r, g, b, a };
    const GLdouble cd[4] = { r, g, b, a };
    const GLubyte cub[4] = { (GLubyte)(r * 255), (GLubyte)(g * 255), (GLubyte)(b * 255), (GLubyte)(a * 255) };
    const GLushort cus[4] = { (GLushort)(r * 65535), (GLushort)(g * 65535), (GLushort)(b * 65535),
                              (GLushort)(a * 65535) };
    const GLuint cui[4] = { (GLuint)(r * 4294967295.0), (GLuint)(g * 4294967295.0),
                            (GLuint)(b * 4294967295.0), (GLuint)(a * 4294967295.0) };
    int type = secondary ? (form / 2) % 8 : (form / 4) % 8, shape = secondary ? form % 2 : form % 4;
#define FORMS(T, arr)                                                                         \
    if (secondary) {                                                                          \
        if (shape == 0) glSecondaryColor3##T(arr[0], arr[1], arr[2]);                         \
        else glSecondaryColor3##T##v(arr);                                                    \
    } else if (shape == 0) glColor3##T(arr[0], arr[1], arr[2]);                               \
    else if (shape == 1) glColor3##T##v(arr);                                                 \
    else if (shape == 2) glColor4##T(arr[0], arr[1], arr[2], arr[3]);                         \
    else glColor4##T##v(arr)
    switch (type) {
    case 0: FORMS(b, cb); break;
    case 1: FORMS(s, cs); break;
    case 2: FORMS(i, ci); break;
    case 3: FORMS(f, cf); break;
    case 4: FORMS(d, cd); break;
    case 5: FORMS(ub, cub); break;
    case 6: FORMS(us, cus); break;
    default: FORMS(ui, cui); break;
    }
#undef FORMS
}

static void normal_form(int form, float x, float y, float z)
{
    const GLbyte b[3] = { (GLbyte)(x * 127), (GLbyte)(y * 127), (GLbyte)(z * 127) };
    const GLshort s[3] = { (GLshort)(x * 32767), (GLshort)(y * 32767), (GLshort)(z * 32767) };
    const GLint i[3] = { (GLint)(x * 2147483647.0), (GLint)(y * 2147483647.0), (GLint)(z * 2147483647.0) };
    const GLfloat f[3] = { x, y, z };
    const GLdouble d[3] = { x, y, z };
    switch (form % 10) {
    case 0: glNormal3b(b[0], b[1], b[2]); break;
    case 1: glNormal3bv(b); break;
    case 2: glNormal3s(s[0], s[1], s[2]); break;
    case 3: glNormal3sv(s); break;
    case 4: glNormal3i(i[0], i[1], i[2]); break;
    case 5: glNormal3iv(i); break;
    case 6: glNormal3f(f[0], f[1], f[2]); break;
    case 7: glNormal3fv(f); break;
    case 8: glNormal3d(d[0], d[1], d[2]); break;
    default: glNormal3dv(d); break;
    }
}

/* Texture coordinates: 4 types × 4 sizes × {scalar, v} = 32 forms, on unit 0 (glTexCoord) or
 * another (glMultiTexCoord). */
static void texcoord_form(int form, GLenum unit, int s, int t)
{
    const GLshort vs[4] = { (GLshort)s, (GLshort)t, 0, 1 };
    const GLint vi[4] = { s, t, 0, 1 };
    const GLfloat vf[4] = { (GLfloat)s, (GLfloat)t, 0, 1 };
    const GLdouble vd[4] = { s, t, 0, 1 };
    int type = (form / 8) % 4, size = (form / 2) % 4 + 1;
    bool v = form % 2;
#define TC(T, a)                                                                               \
    if (unit == GL_TEXTURE0) {                                                                 \
        switch (size * 2 + v) {                                                                \
        case 2: glTexCoord1##T(a[0]); break; case 3: glTexCoord1##T##v(a); break;              \
        case 4: glTexCoord2##T(a[0], a[1]); break; case 5: glTexCoord2##T##v(a); break;        \
        case 6: glTexCoord3##T(a[0], a[1], a[2]); break; case 7: glTexCoord3##T##v(a); break;  \
        case 8: glTexCoord4##T(a[0], a[1], a[2], a[3]); break; default: glTexCoord4##T##v(a); \
        }                                                                                      \
    } else {                                                                                   \
        switch (size * 2 + v) {                                                                \
        case 2: glMultiTexCoord1##T(unit, a[0]); break;                                        \
        case 3: glMultiTexCoord1##T##v(unit, a); break;                                        \
        case 4: glMultiTexCoord2##T(unit, a[0], a[1]); break;                                  \
        case 5: glMultiTexCoord2##T##v(unit, a); break;                                        \
        case 6: glMultiTexCoord3##T(unit, a[0], a[1], a[2]); break;                            \
        case 7: glMultiTexCoord3##T##v(unit, a); break;                                        \
        case 8: glMultiTexCoord4##T(unit, a[0], a[1], a[2], a[3]); break;                      \
        default: glMultiTexCoord4##T##v(unit, a);                                              \
        }                                                                                      \
    }
    switch (type) {
    case 0: TC(s, vs); break;
    case 1: TC(i, vi); break;
    case 2: TC(f, vf); break;
    default: TC(d, vd); break;
    }
#undef TC
}

static void fog_form(int form, float f)
{
    const GLdouble d = f;
    switch (form % 4) {
    case 0: glFogCoordf(f); break;
    case 1: glFogCoordfv(&f); break;
    case 2: glFogCoordd(d); break;
    default: glFogCoorddv(&d); break;
    }
}

/* An 8 × 8 grid of quads, quad k drawn with form k of each command. */
static void forms_grid(bool lit)
{
    static const int corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int k = 0; k < 64; k++) {
        glPushMatrix();
        glTranslatef(-2.0F + 0.5F * (k % 8), -2.0F + 0.5F * (k / 8), 0);
        glScalef(0.45F, 0.45F, 1);
        glBegin(GL_QUADS);
        for (int v = 0; v < 4; v++) {
            float f = 0.25F + 0.75F * (float)((k * 7 + v * 3) % 8) / 7.0F;
            if (lit) {
                normal_form(k + v, 0.3F * (float)(v - 1), 0.4F, 0.8F);
                color_form(k + v, false, f, 1.0F - f * 0.5F, 0.5F, 1.0F);
            } else {
                color_form(3 * 4, false, 0.3F, 0.2F, 0.1F, 1.0F);
                color_form(k + v, true, 0.2F, f * 0.6F, 0.5F, 0);
                fog_form(k + v, f * 10.0F);
            }
            texcoord_form(k + v, GL_TEXTURE0, corner[v][0], corner[v][1]);
            texcoord_form(k * 3 + v, GL_TEXTURE1, corner[v][1], corner[v][0]);
            vertex_form(k + v, corner[v][0], corner[v][1]);
        }
        glEnd();
        glPopMatrix();
    }
}

/* Generic attribute zero as the vertex (GL 2.1, 2.7), form 0..26; the coordinates are 0 or 1,
 * which every form (the unsigned normalized ones included) expresses exactly. */
static void generic_form(int form, int x, int y)
{
    const GLshort s[4] = { (GLshort)x, (GLshort)y, 0, 1 };
    const GLfloat f[4] = { (GLfloat)x, (GLfloat)y, 0, 1 };
    const GLdouble d[4] = { x, y, 0, 1 };
    const GLbyte b[4] = { (GLbyte)x, (GLbyte)y, 0, 1 };
    const GLint i[4] = { x, y, 0, 1 };
    const GLubyte ub[4] = { (GLubyte)x, (GLubyte)y, 0, 1 }, nub[4] = { (GLubyte)(x * 255),
                                                                        (GLubyte)(y * 255), 0, 255 };
    const GLushort us[4] = { (GLushort)x, (GLushort)y, 0, 1 }, nus[4] = { (GLushort)(x * 65535),
                                                                          (GLushort)(y * 65535), 0, 65535 };
    const GLuint ui[4] = { (GLuint)x, (GLuint)y, 0, 1 }, nui[4] = { x ? 0xffffffffu : 0,
                                                                    y ? 0xffffffffu : 0, 0, 0xffffffffu };
    switch (form % 27) {
    case 0: glVertexAttrib2s(0, s[0], s[1]); break;
    case 1: glVertexAttrib2sv(0, s); break;
    case 2: glVertexAttrib2f(0, f[0], f[1]); break;
    case 3: glVertexAttrib2fv(0, f); break;
    case 4: glVertexAttrib2d(0, d[0], d[1]); break;
    case 5: glVertexAttrib2dv(0, d); break;
    case 6: glVertexAttrib3s(0, s[0], s[1], s[2]); break;
    case 7: glVertexAttrib3sv(0, s); break;
    case 8: glVertexAttrib3f(0, f[0], f[1], f[2]); break;
    case 9: glVertexAttrib3fv(0, f); break;
    case 10: glVertexAttrib3d(0, d[0], d[1], d[2]); break;
    case 11: glVertexAttrib3dv(0, d); break;
    case 12: glVertexAttrib4s(0, s[0], s[1], s[2], s[3]); break;
    case 13: glVertexAttrib4sv(0, s); break;
    case 14: glVertexAttrib4f(0, f[0], f[1], f[2], f[3]); break;
    case 15: glVertexAttrib4fv(0, f); break;
    case 16: glVertexAttrib4d(0, d[0], d[1], d[2], d[3]); break;
    case 17: glVertexAttrib4dv(0, d); break;
    case 18: glVertexAttrib4bv(0, b); break;
    case 19: glVertexAttrib4iv(0, i); break;
    case 20: glVertexAttrib4ubv(0, ub); break;
    case 21: glVertexAttrib4usv(0, us); break;
    case 22: glVertexAttrib4uiv(0, ui); break;
    case 23: glVertexAttrib4Nub(0, nub[0], nub[1], nub[2], nub[3]); break;
    case 24: glVertexAttrib4Nubv(0, nub); break;
    case 25: glVertexAttrib4Nusv(0, nus); break;
    default: glVertexAttrib4Nuiv(0, nui); break;
    }
}

/* Generic attribute 1 (not used by fixed-function drawing: it is current state), form 0..13. */
static void generic1_form(int form, float v)
{
    const GLshort s[4] = { (GLshort)(v * 100), 2, 3, 4 };
    const GLbyte nb[4] = { (GLbyte)(v * 127), 0, 0, 127 };
    const GLint ni[4] = { (GLint)(v * 2147483647.0), 0, 0, 2147483647 };
    switch (form % 14) {
    case 0: glVertexAttrib1f(1, v); break;
    case 1: glVertexAttrib1fv(1, &v); break;
    case 2: glVertexAttrib1d(1, v); break;
    case 3: { GLdouble d = v; glVertexAttrib1dv(1, &d); break; }
    case 4: glVertexAttrib1s(1, s[0]); break;
    case 5: glVertexAttrib1sv(1, s); break;
    case 6: glVertexAttrib2f(1, v, 2); break;
    case 7: glVertexAttrib3f(1, v, 2, 3); break;
    case 8: glVertexAttrib4Nbv(1, nb); break;
    case 9: glVertexAttrib4Nsv(1, (const GLshort[4]){ (GLshort)(v * 32767), 0, 0, 32767 }); break;
    case 10: glVertexAttrib4Niv(1, ni); break;
    case 11: glVertexAttrib4Nusv(1, (const GLushort[4]){ 1, 2, 3, 4 }); break;
    case 12: glVertexAttrib4Nuiv(1, (const GLuint[4]){ 1, 2, 3, 4 }); break;
    default: glVertexAttrib4f(1, v, 2, 3, 4); break;
    }
}

/* Attribute 1 keeps one form (one size) through each glBegin/glEnd: Mesa splits a list's
 * quads differently after a size change inside one, which the layer need not predict. */
void generic_row(int first, bool trailing)
{
    static const int corner[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    if (gl_version() < 20)
        return;
    for (int k = 0; k < 9; k++) {
        glPushMatrix();
        glTranslatef(-2.2F + 0.5F * (float)k, -2.3F, 0.3F);
        glScalef(0.45F, 0.45F, 1);
        glBegin(GL_QUADS);
        for (int v = 0; v < 4; v++) {
            glNormal3f(0.3F * (float)(v - 1), 0.4F, 0.8F);
            glColor3f(0.2F + 0.1F * (float)v, 0.8F, 0.4F);
            glTexCoord2i(corner[v][0], corner[v][1]);
            generic1_form(first + k, 0.25F * (float)v);
            generic_form(first + 4 * k + v, corner[v][0], corner[v][1]);
        }
        glEnd();
        glPopMatrix();
    }
    if (!trailing)
        return;
    /* A glBegin/glEnd of no vertex that only sets attribute 1 */
    glBegin(GL_POINTS);
    glVertexAttrib4f(1, 0.5F, 0.25F, 0.125F, 2.0F);
    glEnd();
}

void generic_check(float x, float y, float z, float w)
{
    if (gl_version() < 20)
        return;
    GLfloat a[4];
    glGetVertexAttribfv(1, GL_CURRENT_VERTEX_ATTRIB, a);
    GEOM_EXPECT(a[0] == x && a[1] == y && a[2] == z && a[3] == w);
}

/* Polygon mode LINE: the edge flag decides which edges are drawn. */
static void edge_flags(void)
{
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_POLYGON);
    static const GLboolean no = GL_FALSE;
    for (int k = 0; k < 6; k++) {
        if (k % 2)
            glEdgeFlagv(&no);
        else
            glEdgeFlag(GL_TRUE);
        glColor3f(1, (float)k / 6, 0.2F);
        glVertex2f(1.5F + 0.6F * (float)cos(k * M_PI / 3), 1.4F + 0.6F * (float)sin(k * M_PI / 3));
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_FALSE);
    glVertex2f(-2.4F, 1.0F);
    glEdgeFlag(GL_TRUE);
    glVertex2f(-1.6F, 1.0F);
    glVertex2f(-2.0F, 1.8F);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

/* glMaterial between the primitives of one glBegin/glEnd. */
static void materials(void)
{
    static const GLfloat col[4][4] = { { 1, 0.2F, 0.2F, 1 }, { 0.2F, 1, 0.2F, 1 },
                                       { 0.2F, 0.2F, 1, 1 }, { 1, 1, 0.2F, 1 } };
    static const GLint amb[4] = { 0x40000000, 0x20000000, 0x10000000, 0x7fffffff };
    glEnable(GL_LIGHTING);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 4; k++) {
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, col[k]);
        glMateriali(GL_FRONT_AND_BACK, GL_SHININESS, 10 * k + 1);
        glMaterialiv(GL_FRONT, GL_AMBIENT, amb);
        float x = -2.4F + 0.7F * (float)k;
        glVertex2f(x, -2.4F);
        glVertex2f(x + 0.6F, -2.4F);
        glVertex2f(x + 0.3F, -1.8F);
    }
    glEnd();
    glBegin(GL_QUADS);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50);
    for (int k = 0; k < 2; k++) {
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, col[3 - k]);
        float x = 0.5F + 0.9F * (float)k;
        glVertex2f(x, -2.4F);
        glVertex2f(x + 0.8F, -2.4F);
        glVertex2f(x + 0.8F, -1.7F);
        glVertex2f(x, -1.7F);
    }
    glEnd();
    glDisable(GL_LIGHTING);
}

/* Every primitive mode, smooth and flat. */
static void modes(void)
{
    glPointSize(3);
    glLineWidth(2);
    for (GLenum mode = GL_POINTS; mode <= GL_POLYGON; mode++) {
        glShadeModel(mode % 2 ? GL_FLAT : GL_SMOOTH);
        glPushMatrix();
        glTranslatef(-2.3F + 0.5F * (float)mode, 2.1F, 0.5F);
        glBegin(mode);
        for (int k = 0; k < 8; k++) {
            double a = k * M_PI / 4 + 0.3;
            glColor3f((float)(k % 3) / 2, (float)((k + 1) % 3) / 2, (float)(k % 2));
            glVertex2f(0.2F * (float)cos(a) + (k % 2 ? 0.05F : 0), 0.2F * (float)sin(a));
        }
        glEnd();
        glPopMatrix();
    }
    glShadeModel(GL_SMOOTH);
    glPointSize(1);
    glLineWidth(1);
}

/* The current values after glEnd are the last ones given inside: a rectangle and an array
 * draw without attribute arrays use them. */
static void current_after(void)
{
    glColor3f(0.1F, 0.1F, 0.1F);
    glTexCoord2f(0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9F, 0.6F, 0.3F);
    glTexCoord2f(0.3F, 0.7F);
    glMultiTexCoord2f(GL_TEXTURE1, 0.6F, 0.2F);
    glVertex2f(1.9F, -0.6F);
    glVertex2f(2.4F, -0.6F);
    glVertex2f(2.2F, -0.1F);
    glEnd();
    glRectf(1.9F, 0.0F, 2.4F, 0.4F);
    static const GLfloat tri[] = { 1.9F, 0.5F, 2.4F, 0.5F, 2.2F, 0.9F };
    glVertexPointer(2, GL_FLOAT, 0, tri);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);
    GLfloat c[4], t[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glActiveTexture(GL_TEXTURE1);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    glActiveTexture(GL_TEXTURE0);
    GEOM_EXPECT(c[0] == 0.9F && c[1] == 0.6F && c[2] == 0.3F && c[3] == 1.0F);
    GEOM_EXPECT(t[0] == 0.6F && t[1] == 0.2F && t[2] == 0 && t[3] == 1);
}

void scene_immediate(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glPushMatrix();
    glTranslatef(-1.2F, 0.4F, 0);
    sphere_immediate(1.0F, 16, 10);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0, 0, 0.8F);
    glScalef(0.5F, 0.5F, 1);
    forms_grid(true);
    glDisable(GL_LIGHTING);
    glEnable(GL_COLOR_SUM);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 12);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glTranslatef(2.6F, -2.6F, 0);
    forms_grid(false);
    glDisable(GL_FOG);
    glDisable(GL_COLOR_SUM);
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_COLOR_MATERIAL);
    edge_flags();
    materials();
    modes();
    glEnable(GL_TEXTURE_2D);
    current_after();
    generic_row(0, false);
    generic_row(9 * 4, true);
    generic_check(0.5F, 0.25F, 0.125F, 2.0F);   /* the last value given inside a glBegin/glEnd */
    glDisable(GL_TEXTURE_2D);
    GEOM_ERROR(GL_NO_ERROR);
}

/* ---------------------------------------------------------------------------------------- */
/* Rectangles: all eight forms, lit and textured with the current values. */

void scene_rect(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_TEXTURE_2D);
    const GLdouble d1[2] = { -2.4, 1.2 }, d2[2] = { -1.3, 2.3 };
    const GLfloat f1[2] = { -1.1F, 1.2F }, f2[2] = { 0.0F, 2.3F };
    const GLint i1[2] = { 1, 2 }, i2[2] = { 2, 4 };
    const GLshort s1[2] = { 2, 2 }, s2[2] = { 4, 4 };
    glNormal3f(0.2F, 0.3F, 0.9F);
    glColor3f(1, 0.5F, 0.2F);
    glTexCoord2f(0.2F, 0.3F);
    glRectd(-2.4, -2.4, -1.3, -1.3);
    glColor3f(0.3F, 1, 0.5F);
    glRectf(-1.1F, -2.4F, 0.0F, -1.3F);
    glNormal3f(-0.5F, 0.3F, 0.8F);
    glRectdv(d1, d2);
    glTexCoord2f(0.7F, 0.1F);
    glRectfv(f1, f2);
    glPushMatrix();
    glScalef(0.5F, 0.5F, 1);
    glColor3f(0.2F, 0.4F, 1);
    glRecti(1, -4, 3, -2);
    glRects(3, -1, 4, 1);
    glRectiv(i1, i2);
    glRectsv(s1, s2);
    glPopMatrix();
    /* Reversed corners: the other winding, culled. */
    glEnable(GL_CULL_FACE);
    glRectf(0.5F, 0.5F, 0.2F, 0.2F);
    glRectf(-0.5F, -0.5F, -0.2F, -0.2F);
    glDisable(GL_CULL_FACE);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    GEOM_ERROR(GL_NO_ERROR);
}

/* ---------------------------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    const char *source = NULL, *out = NULL, *cube = NULL;
    int w = 160, h = 160;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--source") && i + 1 < argc)
            source = argv[++i];
        else if (!strcmp(argv[i], "--out") && i + 1 < argc)
            out = argv[++i];
        else if (!strcmp(argv[i], "--cube") && i + 1 < argc)
            cube = argv[++i];
        else if (!strcmp(argv[i], "--no-lists"))
            geom_no_lists = true;
        else if (!strcmp(argv[i], "--size") && i + 1 < argc && sscanf(argv[i + 1], "%dx%d", &w, &h) == 2)
            i++;
        else {
            fprintf(stderr, "cubeshim: error: geom_scene: unknown argument %s\n", argv[i]);
            return 2;
        }
    }
    if (!source || !out || w <= 0 || h <= 0) {
        fprintf(stderr, "usage: geom_scene --source NAME --out FILE.png [--size WxH]\n");
        return 2;
    }
    struct geom_ctx ctx, other;
    if (!geom_ctx_create(&ctx, w, h, NULL))
        return 77;
    geom_scene_setup(w, h);
    bool cubelists = !strcmp(source, "cubelists");
    if (cube || cubelists) {
        GLenum mode = cube && !strcmp(cube, "normal") ? GL_NORMAL_MAP : GL_REFLECTION_MAP;
        geom_cube_setup(mode, !cubelists);
    }
    bool shared = !strcmp(source, "shared");
    if (!strcmp(source, "immediate"))
        scene_immediate();
    else if (!strcmp(source, "rect"))
        scene_rect();
    else if (!strcmp(source, "arrays"))
        scene_arrays(false);
    else if (!strcmp(source, "vbo"))
        scene_arrays(true);
    else if (!strcmp(source, "eval"))
        scene_eval();
    else if (!strcmp(source, "lists"))
        scene_lists();
    else if (!strcmp(source, "toggle"))
        scene_lists_toggle();
    else if (cubelists)
        scene_lists_cube_toggle();
    else if (shared) {
        /* Lists compiled in one context, called in another of its share group. */
        scene_lists();
        if (!geom_ctx_create(&other, w, h, &ctx))
            return 77;
        geom_scene_setup(w, h);
        for (GLuint l = 1; l <= 3; l++)
            GEOM_EXPECT(glIsList(l));
        glEnable(GL_LIGHTING);
        glEnable(GL_COLOR_MATERIAL);
        glPushMatrix();
        glTranslatef(-0.9F, 0.6F, 0);
        glScalef(2.5F, 2.5F, 2.5F);
        glCallList(1);
        glPopMatrix();
        glTranslatef(0.8F, -0.5F, 0);
        glScalef(1.8F, 1.8F, 1.8F);
        glCallList(3);
        GEOM_ERROR(GL_NO_ERROR);
    } else {
        fprintf(stderr, "cubeshim: error: geom_scene: unknown source %s\n", source);
        return 2;
    }
    if (geom_save(shared ? &other : &ctx, out))
        return 1;
    if (shared)
        geom_ctx_destroy(&other);
    geom_ctx_destroy(&ctx);
    return geom_failures ? 1 : 0;
}
