/* SPDX-License-Identifier: MIT */
/** \file glsl_cube.c — a GLSL program that samples a cube map, for the "one clear error" test.
 *
 * Issue 4, part 6: "A program that samples an emulated cube map from GLSL gets one clear
 * `cubeshim: error:` line (suggest `native`), never a crash."  Under clip the faces are host 2D
 * textures, which a samplerCube cannot read; the layer can only say so.  This program does what
 * such a program does, more than once (two program objects, several draws, a re-link), so that
 * "one line" is checked against a program that gives the layer many chances to repeat itself.
 *
 * It prints `center=R,G,B,A expected=R,G,B,A` (the +X face's colour, which the quad's
 * directions select) and `draws=N`; it exits 0 whatever it read back — judging the pixels is the
 * caller's business (on the raw host they must match; under clip they are undefined) — 77 when
 * there is no OSMesa context or no GLSL, 1 when a GL call it needs is missing.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdio.h>
#include <string.h>

#define SIZE 32

static const GLubyte face_colour[6][4] = {
    { 255, 0, 0, 255 }, { 0, 255, 255, 255 }, { 0, 255, 0, 255 },
    { 255, 0, 255, 255 }, { 0, 0, 255, 255 }, { 255, 255, 0, 255 },
};

static const char *const vs_src =
    "#version 110\n"
    "varying vec3 dir;\n"
    "void main() { dir = gl_MultiTexCoord0.xyz; gl_Position = gl_Vertex; }\n";

static const char *const fs_src =
    "#version 110\n"
    "uniform samplerCube cube;\n"
    "varying vec3 dir;\n"
    "void main() { gl_FragColor = textureCube(cube, dir); }\n";

static GLuint make_cube(void)
{
    GLuint tex;
    GLubyte texels[4 * 4 * 4];
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (int f = 0; f < 6; f++) {
        for (int i = 0; i < 16; i++)
            memcpy(texels + 4 * i, face_colour[f], 4);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA, 4, 4, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, texels);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return tex;
}

static GLuint compile(GLenum kind, const char *src)
{
    GLuint s = glCreateShader(kind);
    GLint ok = 0;
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok)
        printf("shader compile failed\n");
    return s;
}

static GLuint make_program(void)
{
    GLuint p = glCreateProgram();
    GLint ok = 0;
    glAttachShader(p, compile(GL_VERTEX_SHADER, vs_src));
    glAttachShader(p, compile(GL_FRAGMENT_SHADER, fs_src));
    glLinkProgram(p);
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok)
        printf("program link failed\n");
    return p;
}

/* A full-window quad whose directions all stay in the +X face's region (|x| dominant). */
static void draw_quad(void)
{
    static const float v[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        glTexCoord3f(1.0f, 0.5f * v[i][1], 0.5f * v[i][0]);
        glVertex2f(v[i][0], v[i][1]);
    }
    glEnd();
}

static int draw_with(GLuint prog, GLint unit)
{
    glUseProgram(prog);
    glUniform1i(glGetUniformLocation(prog, "cube"), unit);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_quad();
    return 1;
}

int main(void)
{
    static GLubyte fb[SIZE * SIZE * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, SIZE, SIZE)) {
        printf("SKIP: no OSMesa context\n");
        return 77;
    }
    const char *ver = (const char *)glGetString(GL_SHADING_LANGUAGE_VERSION);
    if (!ver) {
        printf("SKIP: the host has no GLSL\n");
        return 77;
    }
    glViewport(0, 0, SIZE, SIZE);
    make_cube();
    GLuint a = make_program(), b = make_program();
    int draws = 0;
    draws += draw_with(a, 0);
    draws += draw_with(b, 0);
    glLinkProgram(a);                       /* a re-link: the layer sees the program again */
    draws += draw_with(a, 0);
    draws += draw_with(b, 0);
    glFinish();
    GLubyte px[4];
    glReadPixels(SIZE / 2, SIZE / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glUseProgram(0);
    printf("center=%d,%d,%d,%d expected=%d,%d,%d,%d\n", px[0], px[1], px[2], px[3],
           face_colour[0][0], face_colour[0][1], face_colour[0][2], face_colour[0][3]);
    printf("draws=%d glGetError=0x%04X\n", draws, glGetError());
    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return 0;
}
