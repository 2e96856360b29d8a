/* SPDX-License-Identifier: MIT */
/** \file geom_scene_lists.c — display lists: nesting, glCallLists, COMPILE_AND_EXECUTE, deletion.
 *
 * GL 2.1, 5.4.  Lists 1..3 nest (3 calls 2 calls 1) and hold immediate mode, a rectangle and a
 * compiled vertex-array draw (whose data are those at compile time); glyph lists are called
 * with glCallLists for every type, with list bases (also one set from inside a list); a list
 * compiled with GL_COMPILE_AND_EXECUTE draws at once and again when called; glBegin in one list
 * and glEnd in another; a list of vertices called between glBegin and glEnd; a list of only a
 * colour called there too; glMaterial inside a listed glBegin/glEnd; a deleted list draws
 * nothing; a self-calling list stops at the nesting limit.  (Lists of evaluator commands are in
 * geom_scene_eval.c: their images are compared with a tolerance.)
 */
#include "geom_scene.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static GLfloat tri_arr[3][2] = { { 0, 0 }, { 0.4F, 0 }, { 0.2F, 0.35F } };

static void compile_nested(void)
{
    GLuint first = glGenLists(3);
    GEOM_EXPECT(first == 1);
    for (GLuint l = first; l < first + 3; l++)
        GEOM_EXPECT(glIsList(l));
    glNewList(1, GL_COMPILE);
    glEnable(GL_TEXTURE_2D);
    sphere_immediate(0.5F, 12, 8);
    glDisable(GL_TEXTURE_2D);
    glEndList();
    glNewList(2, GL_COMPILE);
    glPushMatrix();
    glTranslatef(-0.4F, 0.2F, 0);
    glCallList(1);
    glPopMatrix();
    glColor3f(0.9F, 0.8F, 0.1F);
    glNormal3f(0, 0, 1);
    glRectf(0.2F, -0.5F, 0.6F, -0.1F);
    glBegin(GL_TRIANGLES);
    glColor3f(0.1F, 0.9F, 0.4F);
    glVertex2f(0.7F, 0.3F);
    glVertex2f(1.1F, 0.3F);
    glColor3f(0.9F, 0.1F, 0.4F);
    glVertex2f(0.9F, 0.7F);
    glEnd();
    glEndList();
    glVertexPointer(2, GL_FLOAT, 0, tri_arr);
    glEnableClientState(GL_VERTEX_ARRAY);
    glNewList(3, GL_COMPILE);
    glScalef(0.8F, 0.8F, 0.8F);
    glCallList(2);
    glColor3f(0.5F, 0.5F, 1.0F);
    glTranslatef(-0.2F, -0.9F, 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    /* Compiled arrays are dereferenced at compile time. */
    tri_arr[2][1] = -0.35F;
    glDisableClientState(GL_VERTEX_ARRAY);
}

/* Glyph lists: a small quad of colour i, then an advance. */
static GLuint make_glyphs(void)
{
    GLuint g = glGenLists(10);
    for (GLuint i = 0; i < 10; i++) {
        glNewList(g + i, GL_COMPILE);
        glColor3f((float)(i % 3) / 2, (float)(i % 5) / 4, (float)i / 9);
        glBegin(GL_QUADS);
        glVertex2f(0, 0);
        glVertex2f(0.18F, 0);
        glVertex2f(0.18F, 0.18F);
        glVertex2f(0, 0.18F);
        glEnd();
        glTranslatef(0.22F, 0, 0);
        glEndList();
    }
    return g;
}

static void call_lists_every_type(GLuint glyphs)
{
    const GLbyte b[3] = { -5, -3, -1 };          /* with base glyphs + 5 */
    const GLubyte ub[3] = { 1, 2, 3 };
    const GLshort s[3] = { 4, 0, 9 };
    const GLushort us[3] = { 5, 6, 7 };
    const GLint i[3] = { 8, 2, 4 };
    const GLuint ui[3] = { 9, 8, 7 };
    const GLfloat f[3] = { 3.0F, 1.0F, 6.0F };
    const GLubyte b2[6] = { 0, 1, 0, 3, 0, 5 };
    const GLubyte b3[9] = { 0, 0, 2, 0, 0, 4, 0, 0, 6 };
    const GLubyte b4[12] = { 0, 0, 0, 7, 0, 0, 0, 8, 0, 0, 0, 9 };
    struct { GLenum type; const void *names; GLuint base; } rows[] = {
        { GL_BYTE, b, glyphs + 5 }, { GL_UNSIGNED_BYTE, ub, glyphs }, { GL_SHORT, s, glyphs },
        { GL_UNSIGNED_SHORT, us, glyphs }, { GL_INT, i, glyphs }, { GL_UNSIGNED_INT, ui, glyphs },
        { GL_FLOAT, f, glyphs }, { GL_2_BYTES, b2, glyphs }, { GL_3_BYTES, b3, glyphs },
        { GL_4_BYTES, b4, glyphs },
    };
    for (size_t r = 0; r < sizeof rows / sizeof rows[0]; r++) {
        glPushMatrix();
        glTranslatef(r < 5 ? -2.4F : -1.6F, 2.1F - 0.22F * (float)(r % 5), 0.5F);
        glListBase(rows[r].base);
        glCallLists(3, rows[r].type, rows[r].names);
        glPopMatrix();
    }
    /* A list that sets the list base itself. */
    GLuint lb = glGenLists(1);
    glNewList(lb, GL_COMPILE);
    glListBase(glyphs);
    glCallLists(3, GL_UNSIGNED_BYTE, ub);
    glEndList();
    glListBase(0);
    glPushMatrix();
    glTranslatef(-0.8F, 1.0F, 0.5F);
    glCallList(lb);
    glPopMatrix();
    GLint base = -1;
    glGetIntegerv(GL_LIST_BASE, &base);
    GEOM_EXPECT(base == (GLint)glyphs);
    glListBase(0);
}

static void compile_and_execute(void)
{
    GLuint l = glGenLists(1);
    glPushMatrix();
    glTranslatef(0.6F, 1.5F, 0.3F);
    glNewList(l, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k < 6; k++) {
        glColor3f((float)k / 5, 0.5F, 1.0F - (float)k / 5);
        glVertex2f(0.15F * (float)k, (k % 2) * 0.3F);
    }
    glEnd();
    glColor3f(0.7F, 0.2F, 0.2F);
    glRectf(0.9F, 0, 1.1F, 0.3F);
    glEndList();
    glTranslatef(0, 0.4F, 0);
    glCallList(l);
    glPopMatrix();
}

static void split_and_inside(void)
{
    GLuint l = glGenLists(4);
    glNewList(l, GL_COMPILE);                   /* glBegin here ... */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5F, 0);
    glVertex2f(0, 0);
    glVertex2f(0.3F, 0);
    glVertex2f(0.15F, 0.3F);
    glEndList();
    glNewList(l + 1, GL_COMPILE);               /* ... glEnd there */
    glColor3f(0, 0.5F, 1);
    glVertex2f(0.35F, 0);
    glVertex2f(0.65F, 0);
    glVertex2f(0.5F, 0.3F);
    glEnd();
    glEndList();
    glNewList(l + 2, GL_COMPILE);               /* vertices only */
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glTexCoord2f(1, 0);
    glVertex2f(0.3F, 0);
    glTexCoord2f(1, 1);
    glVertex2f(0.3F, 0.3F);
    glTexCoord2f(0, 1);
    glVertex2f(0, 0.3F);
    glEndList();
    glNewList(l + 3, GL_COMPILE);               /* a colour only */
    glColor3f(0.9F, 0.1F, 0.9F);
    glEndList();
    glPushMatrix();
    glTranslatef(1.2F, -0.4F, 0.5F);
    glCallList(l);
    glCallList(l + 1);
    glTranslatef(0, -0.4F, 0);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glCallList(l + 2);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glTranslatef(0.4F, 0, 0);
    glColor3f(0.2F, 0.9F, 0.2F);
    glBegin(GL_TRIANGLES);
    glVertex2f(0, 0);
    glCallList(l + 3);
    glVertex2f(0.3F, 0);
    glVertex2f(0.15F, 0.3F);
    glEnd();
    glPopMatrix();
}

static void material_list(void)
{
    GLuint l = glGenLists(1);
    static const GLfloat red[4] = { 1, 0.1F, 0.1F, 1 }, blue[4] = { 0.1F, 0.2F, 1, 1 };
    glNewList(l, GL_COMPILE);
    glNormal3f(0, 0, 1);
    glBegin(GL_TRIANGLES);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    glVertex2f(0, 0);
    glVertex2f(0.3F, 0);
    glVertex2f(0.15F, 0.3F);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, blue);
    glVertex2f(0.35F, 0);
    glVertex2f(0.65F, 0);
    glVertex2f(0.5F, 0.3F);
    glEnd();
    glEndList();
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(-2.3F, -2.2F, 0.5F);
    glCallList(l);
    glPopMatrix();
    glDisable(GL_LIGHTING);
}

/* Generic attribute zero as the vertex, compiled (GL 2.1, 2.7), and attribute 1 set inside the
 * list's glBegin/glEnd: current after the call.  The last vertex's attribute 1 is form
 * 7 + 8 of generic1_form, glVertexAttrib1fv(1, {0.75}).  (A trailing glBegin/glEnd of
 * no vertex is left out here: Mesa mishandles it in a list, geom_list_current.c.) */
static void generic_list(void)
{
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    generic_row(7, false);
    glEndList();
    glVertexAttrib4f(1, 0, 0, 0, 1);
    glPushMatrix();
    glTranslatef(0.2F, 4.1F, 0);
    glCallList(l);
    glPopMatrix();
    generic_check(0.75F, 0, 0, 1);
    glDeleteLists(l, 1);
}

/* Textured, lit GL_QUADS compiled into a list (the host splits a list's quads its own way). */
static void quads_list(void)
{
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBegin(GL_QUADS);
    for (int k = 0; k < 3; k++) {
        float x = 0.45F * (float)k;
        glNormal3f(0.3F * (float)(k - 1), 0.5F, 0.8F);
        glColor3f(1, 0.3F * (float)k, 0.2F);
        glTexCoord2f(0, 0);
        glVertex3f(x, 0, 0.3F * (float)k);
        glNormal3f(-0.6F, -0.2F, 0.7F);
        glTexCoord2f(3, 0.2F);
        glVertex3f(x + 0.4F, 0.05F, 0);
        glColor3f(0.1F, 1, 0.9F);
        glTexCoord2f(2.6F, 3);
        glVertex3f(x + 0.35F, 0.5F, -0.2F);
        glNormal3f(0.1F, 0.9F, 0.2F);
        glTexCoord2f(0.1F, 2.2F);
        glVertex3f(x - 0.05F, 0.45F, 0.1F);
    }
    glEnd();
    glEndList();
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_TEXTURE_2D);
    glPushMatrix();
    glTranslatef(0.9F, -2.3F, 0.8F);
    glRotatef(-25, 1, 0.2F, 0);
    glCallList(l);
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}

static void deletion_and_nesting_limit(void)
{
    GLuint l = glGenLists(2);
    glNewList(l, GL_COMPILE);
    glColor3f(1, 0, 0);
    glRectf(0, 0, 2, 2);
    glEndList();
    glDeleteLists(l, 1);
    GEOM_EXPECT(!glIsList(l));
    glCallList(l);                              /* nothing */
    glNewList(l + 1, GL_COMPILE);               /* calls itself: stops at the nesting limit */
    glTranslatef(0.012F, 0, 0);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(0, 0);
    glEnd();
    glCallList(l + 1);
    glEndList();
    glPushMatrix();
    glTranslatef(-1.2F, -2.45F, 0.5F);
    glCallList(l + 1);
    glPopMatrix();
    glDeleteLists(l + 1, 100);
    GEOM_EXPECT(!glIsList(l + 1));
}

void scene_lists(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    compile_nested();
    glPushMatrix();
    glTranslatef(-0.8F, 0.2F, 0);
    glCallList(3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.9F, 0.6F, -0.5F);
    glRotatef(30, 0, 1, 0);
    glCallList(2);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    call_lists_every_type(make_glyphs());
    compile_and_execute();
    split_and_inside();
    material_list();
    quads_list();
    generic_list();
    deletion_and_nesting_limit();
    GEOM_ERROR(GL_NO_ERROR);
}

/* ---------------------------------------------------------------------------------------- */
/* Under CS_GEOMTEST_PLAN=q7 the layer emulates while GL_TEXTURE_GEN_Q is on in unit 7 (which
 * has no texture: the image does not change).  Lists compiled with it off are called with it
 * on and the other way round; one list switches it itself, before its geometry. */

static void q7(bool on)
{
    glActiveTexture(GL_TEXTURE7);
    if (on)
        glEnable(GL_TEXTURE_GEN_Q);
    else
        glDisable(GL_TEXTURE_GEN_Q);
    glActiveTexture(GL_TEXTURE0);
}

void scene_lists_toggle(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    GLuint l = glGenLists(3);
    q7(false);
    glNewList(l, GL_COMPILE);
    glEnable(GL_TEXTURE_2D);
    sphere_immediate(0.7F, 12, 8);
    glDisable(GL_TEXTURE_2D);
    glEndList();
    q7(true);
    glNewList(l + 1, GL_COMPILE);
    glCallList(l);
    glTranslatef(0.5F, 0, 0.5F);
    glRectf(0, 0, 0.5F, 0.5F);
    glEndList();
    glNewList(l + 2, GL_COMPILE);
    glActiveTexture(GL_TEXTURE7);
    glEnable(GL_TEXTURE_GEN_Q);
    glActiveTexture(GL_TEXTURE0);
    glCallList(l);
    glEndList();
    glPushMatrix();
    glTranslatef(-1.2F, 0.8F, 0);
    glCallList(l);                          /* compiled off, called on */
    q7(false);
    glTranslatef(1.5F, 0, 0);
    glCallList(l + 1);                      /* compiled on, called off */
    glTranslatef(-1.0F, -1.6F, 0);
    glCallList(l + 2);                      /* switches itself on */
    q7(false);
    glTranslatef(1.5F, 0, 0);
    glCallList(l);                          /* off, off */
    glPopMatrix();
    GEOM_ERROR(GL_NO_ERROR);
}

/* ---------------------------------------------------------------------------------------- */
/* Cube mapping decided when a list is called, not when it is compiled: lists compiled with the
 * cube map off are called with it on, and the other way round; one list switches it on itself
 * before its geometry, another off. */

void scene_lists_cube_toggle(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    GLuint l = glGenLists(4);
    geom_cube_enable(false);
    glNewList(l, GL_COMPILE);
    sphere_immediate(0.7F, 16, 12);
    glEndList();
    geom_cube_enable(true);
    glNewList(l + 1, GL_COMPILE);
    glCallList(l);
    glTranslatef(0.6F, -0.2F, 0.4F);
    glColor3f(0.9F, 0.9F, 0.9F);
    glNormal3f(0.3F, 0.2F, 0.9F);
    glRectf(0, 0, 0.6F, 0.6F);
    glEndList();
    glNewList(l + 2, GL_COMPILE);
    geom_cube_enable(true);
    glCallList(l);
    glEndList();
    glNewList(l + 3, GL_COMPILE);
    geom_cube_enable(false);
    glCallList(l);
    glEndList();
    glPushMatrix();
    glTranslatef(-1.3F, 1.0F, 0);
    glCallList(l);                          /* compiled off, called on */
    geom_cube_enable(false);
    glTranslatef(1.8F, 0, 0);
    glCallList(l + 1);                      /* compiled on, called off */
    glTranslatef(-1.6F, -1.9F, 0);
    glCallList(l + 2);                      /* switches it on */
    glTranslatef(1.6F, 0, 0);
    glCallList(l + 3);                      /* switches it off */
    geom_cube_enable(true);
    glTranslatef(0.6F, 1.1F, 0.5F);
    glScalef(0.5F, 0.5F, 0.5F);
    glCallList(l + 3);                      /* switched off inside, on outside */
    glPopMatrix();
    GEOM_ERROR(GL_NO_ERROR);
}
