/* SPDX-License-Identifier: MIT */
/** \file geom_list_current.c — a list's glBegin/glEnd of attributes only leaves them current.
 *
 * GL 2.1, 5.4: "a display list ... when it is executed, the commands in the list are executed
 * in order, just as if they were issued without using a display list"; 2.7: the current values
 * are the last ones given by the attribute commands, which are legal between glBegin and glEnd.
 * So after calling a list holding glBegin(GL_POINTS), glColor, glNormal, glTexCoord,
 * glVertexAttrib(1) and glEnd with no vertex, those are the current values, as they are after
 * the same commands issued directly (checked too).
 *
 * Mesa 22.3 fails this (a finding: the raw run is expected to fail): the current colour,
 * normal, texture coordinates and attribute 1 read back as uninitialised values.  Under the
 * layer (which owns lists while it emulates) it must pass.  --cube enables a cube map on
 * unit 0 with REFLECTION_MAP texgen (what makes clip emulate).
 */
#include "geom_test.h"

#include <stdio.h>
#include <string.h>

static const GLfloat want_color[4] = { 0.5F, 0.25F, 0.125F, 1.0F };
static const GLfloat want_normal[3] = { 0.25F, 0.5F, 0.75F };
static const GLfloat want_tex[4] = { 0.1F, 0.2F, 0.3F, 0.4F };
static const GLfloat want_attr[4] = { 0.5F, 0.25F, 0.125F, 2.0F };

static void attributes(void)
{
    glBegin(GL_POINTS);
    glColor4fv(want_color);
    glNormal3fv(want_normal);
    glTexCoord4fv(want_tex);
    glVertexAttrib4fv(1, want_attr);
    glEnd();
}

static void reset(void)
{
    glColor4f(0, 0, 0, 1);
    glNormal3f(0, 0, 1);
    glTexCoord4f(0, 0, 0, 1);
    glVertexAttrib4f(1, 0, 0, 0, 1);
}

static int check(const char *how)
{
    GLfloat c[4], n[3], t[4], a[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    glGetVertexAttribfv(1, GL_CURRENT_VERTEX_ATTRIB, a);
    int bad = 0;
    if (memcmp(c, want_color, sizeof c))
        bad++, fprintf(stderr, "%s: current colour %g %g %g %g\n", how, c[0], c[1], c[2], c[3]);
    if (memcmp(n, want_normal, sizeof n))
        bad++, fprintf(stderr, "%s: current normal %g %g %g\n", how, n[0], n[1], n[2]);
    if (memcmp(t, want_tex, sizeof t))
        bad++, fprintf(stderr, "%s: current texcoord %g %g %g %g\n", how, t[0], t[1], t[2], t[3]);
    if (memcmp(a, want_attr, sizeof a))
        bad++, fprintf(stderr, "%s: current attribute 1 %g %g %g %g\n", how, a[0], a[1], a[2], a[3]);
    return bad;
}

int main(int argc, char **argv)
{
    bool cube = argc > 1 && !strcmp(argv[1], "--cube");
    struct geom_ctx g;
    if (!geom_ctx_create(&g, 32, 32, NULL))
        return 77;
    if (cube)
        geom_cube_setup(GL_REFLECTION_MAP, true);
    int bad = 0;
    reset();
    attributes();
    bad += check("issued directly");
    reset();
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    attributes();
    glEndList();
    glCallList(l);
    bad += check("called from a list");
    if (glGetError() != GL_NO_ERROR)
        bad++, fprintf(stderr, "a GL error\n");
    geom_ctx_destroy(&g);
    return bad ? 1 : 0;
}
