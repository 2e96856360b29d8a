/* SPDX-License-Identifier: MIT */
/** \file emu_api_begin.c — what is refused between glBegin and glEnd, and list-name errors, as
 * a transcript.
 *
 * GL 1.5, 2.6.3: "Executing any other GL command between the execution of Begin and the
 * corresponding execution of End results in the error INVALID_OPERATION" (2.5: "the command
 * ... is ignored").  Under emulation the layer owns a cube-mapped glBegin/glEnd (the host never
 * sees it), so it must refuse there what the host would: every case runs once with nothing to
 * emulate (the host's own Begin) and once with a complete cube map and REFLECTION_MAP texgen
 * (the layer's capture).  Commands the layer answers (cube enables, binds, parameters, texgen,
 * queries) and commands it never sees (glEnable(GL_LIGHTING)) alike.
 *
 * run_diff.sh runs it on the raw host and under emulation and compares the transcripts line by
 * line; lines checked with expect_*() hold the spec's answer ("SPEC FAIL", exit 1, otherwise).
 * Exit 77 when no context can be made.
 */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FACE(f) (GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)(f))

static PFNGLACTIVETEXTUREPROC p_glActiveTexture;
static int failures;
static const char *scene;          /* "host" or "cube": which Begin the case runs in */

static const char *name_of(GLenum e)
{
    static char buf[16];
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    default: snprintf(buf, sizeof buf, "0x%04X", e); return buf;
    }
}

/* Every error flag the GL raised since the last call, in order, as one transcript line. */
static GLenum errors_shown(const char *what)
{
    GLenum e = glGetError(), first = e;
    printf("%s [%s]:", what, scene);
    for (int i = 0; i < 8 && (i == 0 || e); i++, e = glGetError())
        printf(" %s", name_of(e));
    printf("\n");
    return first;
}

/* The same, where the spec says what the first one is. */
static void errors(const char *what, GLenum want)
{
    GLenum first = errors_shown(what);
    if (first != want) {
        printf("  SPEC FAIL: %s should give %s\n", what, name_of(want));
        failures++;
    }
}

static void show(const char *what, long long v) { printf("%s [%s] = %lld\n", what, scene, v); }

static void expect_val(const char *what, long long got, long long want)
{
    show(what, got);
    if (got != want) {
        printf("  SPEC FAIL: %s should be %lld\n", what, want);
        failures++;
    }
}

static GLint geti(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

static void drain(void)
{
    while (glGetError())
        ;
}

/* A triangle with `bad` between its first and second vertex. */
static void triangle_with(void (*bad)(void))
{
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(-0.9f, -0.9f, 0);
    bad();
    glVertex3f(0.9f, -0.9f, 0);
    glVertex3f(0.0f, 0.9f, 0);
    glEnd();
}

/* ---------------------------------------------------------------------------------------- */
/* The refused commands, each with the state that must not change */

static GLint sentinel[4];
static GLenum error_inside;
static GLboolean enabled_inside;
static GLuint list_enable_lighting, list_enable_cube, list_color;

static void b_enable_cube(void) { glEnable(GL_TEXTURE_CUBE_MAP); }
static void b_disable_cube(void) { glDisable(GL_TEXTURE_CUBE_MAP); }
static void b_lighting(void) { glEnable(GL_LIGHTING); }
static void b_bind(void) { glBindTexture(GL_TEXTURE_CUBE_MAP, 7); }
static void b_param(void)
{
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
}
static void b_texgen(void) { glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); }
static void b_get(void) { glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, sentinel); }
static void b_active(void) { p_glActiveTexture(GL_TEXTURE1); }
static void b_matrix_mode(void) { glMatrixMode(GL_TEXTURE); }
static void b_scale(void) { glScalef(2, 2, 2); }
static void b_teximage(void)
{
    static const GLubyte texel[4] = { 255, 0, 0, 255 };
    glTexImage2D(FACE(0), 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
}
static void b_get_error(void) { error_inside = glGetError(); }
static void b_is_enabled(void) { enabled_inside = glIsEnabled(GL_TEXTURE_CUBE_MAP); }
static void b_new_list(void) { glNewList(50, GL_COMPILE); }
static void b_push_attrib(void) { glPushAttrib(GL_TEXTURE_BIT); }
static void b_call_lighting(void) { glCallList(list_enable_lighting); }
static void b_call_cube(void) { glCallList(list_enable_cube); }
static void b_allowed(void)
{
    glColor3f(1, 1, 1);
    glMaterialf(GL_FRONT, GL_SHININESS, 8);
    glEdgeFlag(GL_TRUE);
    glCallList(list_color);
}
static void b_call_zero(void) { glCallList(0); }

static GLfloat modelview0(void)
{
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    return m[0];
}

static void refused(void)
{
    GLint cube_on = glIsEnabled(GL_TEXTURE_CUBE_MAP);
    GLint binding = geti(GL_TEXTURE_BINDING_CUBE_MAP);
    triangle_with(cube_on ? b_disable_cube : b_enable_cube);
    errors("glEnable/glDisable(CUBE_MAP) in Begin", GL_INVALID_OPERATION);
    expect_val("cube enable after it", glIsEnabled(GL_TEXTURE_CUBE_MAP), cube_on);
    triangle_with(b_lighting);
    errors("glEnable(LIGHTING) in Begin", GL_INVALID_OPERATION);
    expect_val("lighting after it", glIsEnabled(GL_LIGHTING), GL_FALSE);
    triangle_with(b_bind);
    errors("glBindTexture in Begin", GL_INVALID_OPERATION);
    expect_val("cube binding after it", geti(GL_TEXTURE_BINDING_CUBE_MAP), binding);
    triangle_with(b_param);
    errors("glTexParameteri in Begin", GL_INVALID_OPERATION);
    GLint filter = 0;
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &filter);
    expect_val("cube MIN_FILTER after it", filter, GL_LINEAR);
    GLint mode_s = 0;
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &mode_s);
    triangle_with(b_texgen);
    errors("glTexGeni in Begin", GL_INVALID_OPERATION);
    GLint mode_after = 0;
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &mode_after);
    expect_val("S texgen mode after it", mode_after, mode_s);
    sentinel[0] = -777;
    triangle_with(b_get);
    errors("glGetIntegerv in Begin", GL_INVALID_OPERATION);
    expect_val("what glGetIntegerv wrote in Begin", sentinel[0], -777);
    triangle_with(b_active);
    errors("glActiveTexture in Begin", GL_INVALID_OPERATION);
    expect_val("active texture after it", geti(GL_ACTIVE_TEXTURE), GL_TEXTURE0);
    triangle_with(b_matrix_mode);
    errors("glMatrixMode in Begin", GL_INVALID_OPERATION);
    expect_val("matrix mode after it", geti(GL_MATRIX_MODE), GL_MODELVIEW);
    triangle_with(b_scale);
    errors("glScalef in Begin", GL_INVALID_OPERATION);
    expect_val("modelview[0] after it", (long long)modelview0(), 1);
    triangle_with(b_teximage);
    errors("glTexImage2D in Begin", GL_INVALID_OPERATION);
    GLint w = -1;
    glGetTexLevelParameteriv(FACE(0), 0, GL_TEXTURE_WIDTH, &w);
    expect_val("+X width after it", w, 4);
    /* 2.5: "No other errors are recorded until GetError is called": the host's error from
     * before the Begin is the first, not the one the layer raises inside it. */
    glPopMatrix();
    triangle_with(b_teximage);
    errors("glPopMatrix underflowing, then glTexImage2D in Begin", GL_STACK_UNDERFLOW);
    glPopMatrix();
    triangle_with(cube_on ? b_disable_cube : b_enable_cube);
    errors("glPopMatrix underflowing, then glEnable(CUBE_MAP) in Begin", GL_STACK_UNDERFLOW);
    triangle_with(b_push_attrib);
    errors("glPushAttrib in Begin", GL_INVALID_OPERATION);
    expect_val("attribute stack depth after it", geti(GL_ATTRIB_STACK_DEPTH), 0);
    triangle_with(b_new_list);
    errors("glNewList in Begin", GL_INVALID_OPERATION);
    expect_val("LIST_INDEX after it", geti(GL_LIST_INDEX), 0);
}

static void queries_and_lists(void)
{
    error_inside = 0x5A5A;
    triangle_with(b_get_error);
    errors("glGetError in Begin", GL_INVALID_OPERATION);
    show("what glGetError returned in Begin", error_inside);   /* Mesa: 0 */
    enabled_inside = 0x5A;
    triangle_with(b_is_enabled);
    errors("glIsEnabled in Begin", GL_INVALID_OPERATION);
    show("what glIsEnabled returned in Begin", enabled_inside);
    /* 5.4: a called list's commands execute as if given there. */
    triangle_with(b_call_lighting);
    errors("a list enabling LIGHTING called in Begin", GL_INVALID_OPERATION);
    expect_val("lighting after it", glIsEnabled(GL_LIGHTING), GL_FALSE);
    GLint cube_on = glIsEnabled(GL_TEXTURE_CUBE_MAP);
    if (!cube_on) {
        triangle_with(b_call_cube);
        errors("a list enabling CUBE_MAP called in Begin", GL_INVALID_OPERATION);
        expect_val("cube enable after it", glIsEnabled(GL_TEXTURE_CUBE_MAP), GL_FALSE);
    }
    triangle_with(b_allowed);
    errors("Color, Material, EdgeFlag, a list of Color in Begin", GL_NO_ERROR);
    triangle_with(b_call_zero);
    errors_shown("glCallList(0) in Begin (Mesa: INVALID_VALUE)");
}

/* glArrayElement and glEvalCoord read the host's state inside a capture. */
static void arrays_and_eval(void)
{
    static const GLfloat pos[] = { -0.9f, -0.9f, 0, 0.9f, -0.9f, 0, 0, 0.9f, 0 };
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glEnableClientState(GL_VERTEX_ARRAY);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glScalef(3, 3, 3);
    glArrayElement(1);
    glArrayElement(2);
    glEnd();
    glDisableClientState(GL_VERTEX_ARRAY);
    errors("glScalef between glArrayElement in Begin", GL_INVALID_OPERATION);
    expect_val("modelview[0] after it", (long long)modelview0(), 1);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, pos);
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_TRIANGLES);
    glEvalCoord1f(0);
    glEnable(GL_LIGHTING);
    glEvalCoord1f(0.5f);
    glEvalCoord1f(1);
    glEnd();
    glDisable(GL_MAP1_VERTEX_3);
    errors("glEnable(LIGHTING) between glEvalCoord in Begin", GL_INVALID_OPERATION);
    expect_val("lighting after it", glIsEnabled(GL_LIGHTING), GL_FALSE);
}

/* "host": nothing to emulate; "cube": a complete cube map with REFLECTION_MAP texgen. */
static void run_scene_setup(bool cube)
{
    if (cube) {
        glEnable(GL_TEXTURE_CUBE_MAP);
        for (GLenum c = GL_S; c <= GL_R; c++) {
            glTexGeni(c, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
            glEnable(GL_TEXTURE_GEN_S + (c - GL_S));
        }
    }
    errors("scene set-up", GL_NO_ERROR);
}

static void run_scene_reset(void)
{
    glDisable(GL_TEXTURE_CUBE_MAP);
    for (GLenum c = GL_S; c <= GL_R; c++)
        glDisable(GL_TEXTURE_GEN_S + (c - GL_S));
    drain();
}

static void run_scene(const char *name, bool cube)
{
    scene = name;
    run_scene_setup(cube);
    refused();
    queries_and_lists();
    arrays_and_eval();
    run_scene_reset();
}

/* ---------------------------------------------------------------------------------------- */
/* List names and compiled errors */

/* 2.6.1: a Begin with a mode that is not a primitive type is INVALID_ENUM and opens nothing:
 * what follows is outside Begin/End. */
static void invalid_begin(void)
{
    scene = "invalid mode";
    glBegin(0x1234);
    errors("glBegin(0x1234)", GL_INVALID_ENUM);
    glEnable(GL_TEXTURE_CUBE_MAP);
    errors("glEnable(CUBE_MAP) after it", GL_NO_ERROR);
    expect_val("cube enable after it", glIsEnabled(GL_TEXTURE_CUBE_MAP), GL_TRUE);
    glEnd();
    errors("glEnd after it", GL_INVALID_OPERATION);
    glDisable(GL_TEXTURE_CUBE_MAP);
    drain();
}

static void lists(void)
{
    scene = "lists";
    glCallList(0);
    errors_shown("glCallList(0) (Mesa: INVALID_VALUE)");
    glNewList(60, GL_COMPILE);
    glCallList(0);
    errors("glCallList(0) compiled", GL_NO_ERROR);
    glEndList();
    glCallList(60);
    errors_shown("a list holding glCallList(0), called");
    glNewList(61, GL_COMPILE);
    /* 3.8.2: CopyTexImage2D takes no proxy target (INVALID_ENUM), an error of execution. */
    glCopyTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 0, 0, 4, 4, 0);
    glCopyTexSubImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, 0, 0, 0, 0, 2, 2);
    errors("CopyTexImage2D/CopyTexSubImage2D(PROXY_CUBE_MAP) compiled", GL_NO_ERROR);
    glEndList();
    glCallList(61);
    errors("that list called", GL_INVALID_ENUM);
    glCopyTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 0, 0, 4, 4, 0);
    errors("CopyTexImage2D(PROXY_CUBE_MAP)", GL_INVALID_ENUM);
}

/* Inside a compiled glBegin: the host (Mesa) drops a compiled command and makes it an error
 * of the list instead, raised when the list is called (and at once under COMPILE_AND_EXECUTE);
 * what 5.4 executes at once (queries) runs as usual.  Compared with the host only: the spec
 * leaves open when the error of a list's command inside Begin shows. */
static void compiled(bool cube)
{
    run_scene_setup(cube);
    glNewList(70, GL_COMPILE);
    triangle_with(b_bind);
    triangle_with(b_scale);
    errors_shown("glBindTexture, glScalef in a compiled Begin");
    sentinel[0] = -777;
    triangle_with(b_get);
    errors_shown("glGetIntegerv in a compiled Begin");
    show("what it wrote", sentinel[0]);
    glEndList();
    glCallList(70);
    errors_shown("that list called");
    show("cube binding after it", geti(GL_TEXTURE_BINDING_CUBE_MAP));
    show("modelview[0] after it", (long long)modelview0());
    glNewList(71, GL_COMPILE_AND_EXECUTE);
    triangle_with(b_active);
    errors_shown("glActiveTexture in a COMPILE_AND_EXECUTE Begin");
    glEndList();
    show("active texture after it", geti(GL_ACTIVE_TEXTURE));
    glCallList(71);
    errors_shown("that list called");
    show("active texture after it", geti(GL_ACTIVE_TEXTURE));
    run_scene_reset();
}

int main(void)
{
    static GLubyte buf[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "emu_api_begin: no OSMesa context\n");
        return 77;
    }
    p_glActiveTexture = (PFNGLACTIVETEXTUREPROC)OSMesaGetProcAddress("glActiveTexture");
    if (!p_glActiveTexture) {
        fprintf(stderr, "emu_api_begin: no glActiveTexture\n");
        return 77;
    }
    printf("info renderer %s\n", (const char *)glGetString(GL_RENDERER));
    GLubyte img[4 * 4 * 4];
    for (int f = 0; f < 6; f++) {
        memset(img, 40 * f, sizeof img);
        glTexImage2D(FACE(f), 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    list_enable_lighting = glGenLists(3);
    list_enable_cube = list_enable_lighting + 1;
    list_color = list_enable_lighting + 2;
    glNewList(list_enable_lighting, GL_COMPILE);
    glEnable(GL_LIGHTING);
    glEndList();
    glNewList(list_enable_cube, GL_COMPILE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEndList();
    glNewList(list_color, GL_COMPILE);
    glColor3f(0.5f, 0.5f, 0.5f);
    glEndList();
    scene = "setup";
    errors("set-up", GL_NO_ERROR);
    run_scene("host", false);
    run_scene("cube", true);
    lists();
    invalid_begin();
    scene = "compiled, host";
    compiled(false);
    scene = "compiled, cube";
    compiled(true);
    printf("%d spec failures\n", failures);
    OSMesaDestroyContext(ctx);
    return failures ? 1 : 0;
}
