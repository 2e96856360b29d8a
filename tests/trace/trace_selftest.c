/* SPDX-License-Identifier: MIT */
/** \file trace_selftest.c — GL calls that carry cube-map values in every form apitrace prints,
 * and look-alikes that do not, for the trace scanner's self-test (tests/trace/trace_selftest.py).
 *
 * Run without the layer, under egltrace.so, on an EGL surfaceless desktop-GL compatibility
 * context.  Each call below is listed in trace_selftest.py as one that the scanner must flag
 * (a cube-map enumerant as a name or as a number, a cube texgen mode, a cube enable, samplerCube
 * in shader text) or must not flag (the same numbers as a size or a coordinate, 2D targets,
 * the extension string coming back).  Exit 77 without such a context.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <stdio.h>

static int make_context(void)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLDisplay dpy = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                               NULL) : EGL_NO_DISPLAY;
    EGLint major, minor, n = 0;
    EGLConfig cfg = NULL;
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor) || !eglBindAPI(EGL_OPENGL_API))
        return 0;
    const EGLint cfg_attr[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
    eglChooseConfig(dpy, cfg_attr, &cfg, 1, &n);
    const EGLint ctx_attr[] = {
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE,
    };
    EGLContext ctx = eglCreateContext(dpy, n ? cfg : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, ctx_attr);
    return ctx != EGL_NO_CONTEXT && eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx);
}

static void shader(const char *src)
{
    GLuint s = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    glDeleteShader(s);
}

/* Must be flagged. */
static void forbidden(void)
{
    GLint i = 0;
    GLint iv[1] = { GL_REFLECTION_MAP };
    GLfloat fv[1] = { (GLfloat)GL_NORMAL_MAP };
    GLdouble dv[1] = { (GLdouble)GL_NORMAL_MAP };
    GLubyte texel[4] = { 0 };
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, (GLfloat)GL_REFLECTION_MAP);
    glTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, iv);
    glTexGenfv(GL_T, GL_TEXTURE_GEN_MODE, fv);
    glTexGendv(GL_S, GL_TEXTURE_GEN_MODE, dv);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glIsEnabled(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 7);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 texel);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_TEXTURE_WIDTH, &i);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &i);
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &i);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    shader("#version 110\nuniform samplerCube env;\n"
           "void main() { gl_FragColor = textureCube(env, vec3(1.0)); }\n");
}

/* Must not be flagged: the same numbers where no enum is meant, and neighbouring enums. */
static void clean(void)
{
    GLfloat fv[1] = { (GLfloat)GL_OBJECT_LINEAR };
    GLuint buf = 0;
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGenfv(GL_T, GL_TEXTURE_GEN_MODE, fv);
    glEnable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_2D);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLfloat)GL_LINEAR);
    glGenBuffers(1, &buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf);
    glBufferData(GL_ARRAY_BUFFER, 34067, NULL, GL_STATIC_DRAW);   /* = 0x8513, as a size */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &buf);
    glBegin(GL_POINTS);
    glVertex2i(34065, 34066);                                        /* = 0x8511, 0x8512 */
    glEnd();
    glGetString(GL_EXTENSIONS);              /* comes back with GL_ARB_texture_cube_map */
    shader("#version 110\nuniform sampler2D tex;\n"
           "void main() { gl_FragColor = texture2D(tex, vec2(0.5)); }\n");
}

int main(void)
{
    if (!make_context()) {
        printf("SKIP: no EGL surfaceless desktop GL context\n");
        return 77;
    }
    glClearColor(0.25f, 0.0f, 0.0f, 1.0f);          /* marker: forbidden calls follow */
    forbidden();
    glClearColor(0.5f, 0.0f, 0.0f, 1.0f);           /* marker: clean calls follow */
    clean();
    glClearColor(0.75f, 0.0f, 0.0f, 1.0f);          /* marker: the end */
    glFinish();
    while (glGetError() != GL_NO_ERROR) {
    }
    printf("done\n");
    return 0;
}
