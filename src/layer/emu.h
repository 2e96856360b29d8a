/* SPDX-License-Identifier: MIT */
/** \file emu.h — the emulating backends' shared front end: what they agree on.
 *
 * Under `clip`, `spheremap` and `paraboloid` the host never sees a cube-map enumerant, a
 * cube-map texgen mode or a cube-map enable.  The front end (src/layer/emu_*.c) answers the
 * whole cube-map API from the shadow state, keeps each cube object's six faces in six host 2D
 * textures, owns texture names and display lists, and captures geometry.  At each draw it builds
 * a plan (which units need the layer's help); if none does, the draw goes to the host untouched.
 * Otherwise the captured primitives go to the backend's draw(), which turns them into host 2D
 * drawing with cs_emu_host_*() and cs_emu_emit().
 *
 * Ownership: emu.c, emu_api*.c (texture objects, images, parameters, queries, errors, attribute
 * stack, texgen modes, FBO attachments, GLSL check, their display-list ops) and emu_plan.c
 * (plan, host set-up, per-vertex texture coordinates); emu_geom.c (immediate mode, arrays, buffer objects, rectangles,
 * evaluators, emission) and emu_lists.c (display lists); backends in src/backends/.
 */
#pragma once

#include "cs_layer.h"
#include "cs_texgen.h"

/** Fixed-function units the emulation serves (Mesa has 8). */
#define CS_EMU_UNITS 8

/* ---------------------------------------------------------------------------------------- */
/* Texture objects under emulation (cs_texture.emu points at one of these). */

/** The texture parameters a cube object's glPushAttrib(TEXTURE_BIT) frame holds. */
#define CS_EMU_ATTRIB_PARAMS 16

struct cs_emu_texture {
    GLuint host_name;              /* 1D/2D/3D: the host texture standing for it (0 = none yet) */
    GLuint face_host[6];           /* cube map: one host 2D texture per face, +X..-Z */
    unsigned images_serial;        /* bumped on any change of a face's images or of parameters */
    void *derived;                 /* a backend's maps built from the faces (sphere, paraboloid) */
    void (*free_derived)(struct cs_context *c, void *derived);
    /* cube map: the parameters glPushAttrib(TEXTURE_BIT) saves, as the host holds them, kept
     * up to date by the layer's own parameter changes (emu_api_param.c) so that a push asks
     * the host nothing */
    GLfloat attrib[CS_EMU_ATTRIB_PARAMS][4];
    unsigned attrib_ok;            /* bit k: attrib[k] known (the host has that parameter) */
    bool attrib_known;
};

/** The emulation data of a texture, created on demand (NULL only when out of memory). */
struct cs_emu_texture *cs_emu_texture(struct cs_context *c, struct cs_texture *t);

/* ---------------------------------------------------------------------------------------- */
/* Captured geometry */

/** One vertex as the program gave it, in object space, with every current attribute. */
struct cs_emu_vertex {
    GLfloat pos[4];
    GLfloat normal[3];
    GLfloat color[4];
    GLfloat secondary[3];
    GLfloat fog;
    GLfloat edge;                  /* edge flag, 1 or 0 */
    GLfloat tex[CS_EMU_UNITS][4];
};

/* Which attributes a primitive carries explicitly (the others are the host's current values,
 * which the capture copied in; emitting them is harmless but costs calls). */
enum {
    CS_ATTR_NORMAL = 1u << 0,
    CS_ATTR_COLOR = 1u << 1,
    CS_ATTR_SECONDARY = 1u << 2,
    CS_ATTR_FOG = 1u << 3,
    CS_ATTR_EDGE = 1u << 4,
    CS_ATTR_TEX0 = 1u << 8,        /* CS_ATTR_TEX0 << unit */
};

/** How the program gave a draw's vertices.  The host may triangulate differently per path
 * (llvmpipe splits GL_QUADS of glBegin/glDrawArrays along 0-2 unless the draw needs clipping,
 * those of glDrawElements and display lists along 1-3); clip matches it. */
enum cs_emu_source {
    CS_SOURCE_UNKNOWN,             /* treated as immediate mode */
    CS_SOURCE_IMMEDIATE,           /* glBegin/glEnd, glRect */
    CS_SOURCE_ARRAYS,              /* glDrawArrays, glMultiDrawArrays */
    CS_SOURCE_ELEMENTS,            /* glDrawElements, glDrawRangeElements, glArrayElement */
    CS_SOURCE_LIST,                /* executed from a display list */
    CS_SOURCE_EVAL,                /* evaluators */
};

/** A draw's primitives, all of one GL mode (GL_POINTS ... GL_POLYGON) as the program issued
 * them: n vertices, interpreted by `mode` exactly as the host would. */
struct cs_emu_prims {
    GLenum mode;
    const struct cs_emu_vertex *v;
    size_t n;
    unsigned attrs;
    unsigned source;               /* enum cs_emu_source (0 when the front end does not say) */
};

/* ---------------------------------------------------------------------------------------- */
/* The plan: what a draw needs from the layer, learnt at draw time. */

enum cs_emu_unit_kind {
    CS_UNIT_HOST,                  /* the host does everything on this unit */
    CS_UNIT_CUBE,                  /* a complete cube map is the effective target: emulate */
    CS_UNIT_OFF,                   /* cube map enabled but incomplete: "as if disabled" */
    CS_UNIT_TEXGEN,                /* not a cube map, but a cube texgen mode (REFLECTION_MAP,
                                    * NORMAL_MAP) is enabled: the layer generates coordinates */
};

struct cs_emu_unit_plan {
    enum cs_emu_unit_kind kind;
    struct cs_texture *cube;       /* CS_UNIT_CUBE: the bound cube map */
    unsigned cpu_coords;           /* bit per coordinate S,T,R,Q the layer generates */
    GLenum gen_mode[4];            /* shadow texgen modes (cube modes included) */
    unsigned gen_enabled;
    GLfloat obj_plane[4][4];       /* host's OBJECT_PLANE per coordinate */
    GLfloat eye_plane[4][4];       /* host's EYE_PLANE (already in eye space) */
    GLfloat tex_matrix[16];        /* host's texture matrix of the unit, column-major */
};

struct cs_emu_plan {
    unsigned cube_units, off_units, texgen_units;   /* masks over units */
    struct cs_emu_unit_plan unit[CS_EMU_UNITS];
    GLfloat modelview[16];
    GLfloat projection[16];
    GLfloat normal_matrix[9];      /* inverse transpose of the modelview's upper 3x3 */
    bool normalize, rescale_normal;
    GLint viewport[4];
    unsigned key;                  /* a hash of what matters, for the backends' caches */
    /* Front end only (emu_plan.c): the same state in double precision, ready for
     * cs_emu_texcoord.  Backends do not read it. */
    struct {
        double modelview[16];
        struct cs_normal_xform normal;
        struct cs_texgen_unit texgen[CS_EMU_UNITS];   /* enabled = the unit's cpu_coords */
        double tex_matrix[CS_EMU_UNITS][16];
        unsigned needs;                               /* per unit: bit 0 eye coords, bit 1 normal */
    } priv;
};

/** Build the plan for the draw about to happen.  Returns false when nothing needs the layer:
 * then the caller passes the draw to the host untouched. */
bool cs_emu_plan_build(struct cs_context *c, struct cs_emu_plan *p);

/** Texture coordinates (s,t,r,q) of unit u at vertex v, with the layer's texgen for the
 * plan's cpu_coords; for CS_UNIT_CUBE units the texture matrix is applied too (the result is
 * the cube-map direction (s,t,r) and q), for other units it is left to the host. */
void cs_emu_texcoord(const struct cs_emu_plan *p, unsigned u, const struct cs_emu_vertex *v,
                     GLfloat out[4]);
/** cs_emu_texcoord of many vertices at once (the same values): for k < n and vertex i =
 * index[k] (k when index is NULL), the first ncomp (<= 4) coordinates of v[i] to out + i *
 * out_stride floats. */
void cs_emu_texcoords(const struct cs_emu_plan *p, unsigned u, const struct cs_emu_vertex *v,
                      const unsigned *index, size_t n, GLfloat *out, size_t out_stride,
                      unsigned ncomp);

/** Host state for drawing a plan's pieces: every CS_UNIT_CUBE unit gets GL_TEXTURE_2D enabled
 * (and 1D/3D off), texgen off and an identity texture matrix; CS_UNIT_TEXGEN units texgen off
 * for their cpu_coords; CS_UNIT_OFF units all targets off.  End restores exactly what the
 * program had.  cs_emu_host_faces() binds, on each cube unit, the face given (0..5), or for a
 * backend's own map a host texture name given with cs_emu_host_bind(). */
void cs_emu_host_begin(struct cs_context *c, const struct cs_emu_plan *p);
void cs_emu_host_faces(struct cs_context *c, const struct cs_emu_plan *p,
                       const signed char face[CS_EMU_UNITS]);
void cs_emu_host_bind(struct cs_context *c, unsigned unit, GLuint host_texture);
void cs_emu_host_end(struct cs_context *c, const struct cs_emu_plan *p);

/** Send vertices to the host as primitives of `mode` with the attributes in `attrs` (unit
 * coordinates included per CS_ATTR_TEX0 << u), through host vertex arrays from our memory; the
 * program's array state and buffer bindings are saved and restored around it.  Called from a
 * backend's draw(), it draws indexed when the primitives came from glDrawElements or a display
 * list (the host triangulates those quads along 1-3, others along 0-2).  The front end sets
 * the host's current values back after draw(), whatever was emitted.  Emitting every
 * attribute, not only `attrs`, is what the host's own immediate mode does (it keeps every
 * attribute once used in its vertices): constant and per-vertex attributes may round
 * differently by one level on Mesa. */
void cs_emu_emit(struct cs_context *c, GLenum mode, const struct cs_emu_vertex *v, size_t n,
                 unsigned attrs);

/** The bracket around a host draw from the layer's own client memory, for cs_emu_emit() and a
 * backend's own emission: begin saves the host's ARRAY/ELEMENT_ARRAY buffer bindings (and
 * unbinds them), its client active texture and its client vertex-array state, and disables
 * generic array 0 (a compatibility context takes it as the position); end gives all of it
 * back.  Between them the caller sets its arrays and draws. */
struct cs_emu_client_save { GLint array_buf, element_buf, client_unit; };
void cs_emu_client_draw_begin(struct cs_context *c, struct cs_emu_client_save *s);
void cs_emu_client_draw_end(struct cs_context *c, const struct cs_emu_client_save *s);

/* ---------------------------------------------------------------------------------------- */
/* What an emulating backend provides */

struct cs_emu_backend {
    /** Draw primitives that the plan says need emulation.  Host set-up and emission are the
     * backend's, with the helpers above. */
    void (*draw)(struct cs_context *c, const struct cs_emu_plan *p, const struct cs_emu_prims *g);
    /** A cube map's images or parameters changed (derived maps are stale). Optional. */
    void (*cube_changed)(struct cs_context *c, struct cs_texture *cube);
    /** Per-context set-up and tear-down. Optional. */
    void (*attach)(struct cs_context *c);
    void (*detach)(struct cs_context *c);
};

/** An emulating backend's cs_backend.attach calls this: it installs the front end's hooks in
 * the context's dispatch and remembers the backend.  */
void cs_emu_attach(struct cs_context *c, const struct cs_emu_backend *b);
void cs_emu_detach(struct cs_context *c);
/** An emulating backend can run wherever there is a fixed-function pipeline. */
bool cs_emu_usable(const struct cs_host_info *info, const char **why);

/* The two halves of the front end install their hooks into the context's dispatch. */
void cs_emu_api_install(struct cs_context *c, struct cs_dispatch *d);   /* emu_api.c */
void cs_emu_geom_install(struct cs_context *c, struct cs_dispatch *d);  /* emu_geom.c, emu_lists.c */
void cs_emu_geom_fini(struct cs_context *c);

/* ---------------------------------------------------------------------------------------- */
/* Display lists under emulation (emu_lists.c)
 *
 * While the program compiles a list, the layer keeps a host display list open (the "host
 * segment", GL_COMPILE or GL_COMPILE_AND_EXECUTE as the program asked), so every command the
 * layer does not intercept is compiled by the host as usual.  A hook that must act when the
 * list is CALLED (a cube-related texture operation, a cube enable, a texgen mode, a binding,
 * glPushAttrib ...) records an operation instead:
 *
 *     struct bind_op { struct cs_emu_op base; GLenum target; GLuint name; };
 *     static void exec_bind(struct cs_context *c, const struct cs_emu_op *op) { ... }
 *     ...
 *     struct bind_op op = { { exec_bind, NULL, sizeof op }, target, name };
 *     if (cs_emu_list_record(c, &op.base))
 *         exec_bind(c, &op.base);              // not compiling: execute now
 *
 * cs_emu_list_record() closes the host segment, copies the op (op->size bytes: the header and
 * the payload after it; pointers inside it must point at memory the op owns, e.g. a texel copy
 * allocated by the hook and freed by `release`), executes it too under GL_COMPILE_AND_EXECUTE,
 * and opens the next segment.  It returns true when no list is being compiled: the caller then
 * executes the op itself.  exec() runs with no host list open; release() (optional) runs when the
 * list is deleted or redefined, possibly with no context current: free memory, drop references,
 * make no GL calls.
 *
 * Commands that are never compiled (5.4: GenTextures, DeleteTextures, IsTexture, Get*, the
 * PROXY_TEXTURE_CUBE_MAP TexImage, client state, Flush, Finish, ...) simply execute: their hooks
 * do not call cs_emu_list_record.  Such a hook must not make a host call that the host would
 * compile (it would land in the open host segment); cs_emu_list_compiling() tells when. */

struct cs_emu_op {
    void (*exec)(struct cs_context *c, const struct cs_emu_op *op);
    void (*release)(struct cs_context *c, struct cs_emu_op *op);
    size_t size;                   /* bytes of the whole op, header included */
};

/** Record op into the list being compiled (see above).  True: not compiling, execute it now. */
bool cs_emu_list_record(struct cs_context *c, const struct cs_emu_op *op);
/** GL_COMPILE or GL_COMPILE_AND_EXECUTE while the program compiles a list, else 0. */
GLenum cs_emu_list_compiling(struct cs_context *c);
/** The list state the layer owns: GL_LIST_INDEX, GL_LIST_MODE, GL_LIST_BASE (the host's answers
 * would name its own segments).  Returns false for other pnames.  For the Get* hooks. */
bool cs_emu_list_get(struct cs_context *c, GLenum pname, GLint *value);

/** The backend of an emulating context. */
const struct cs_emu_backend *cs_emu_backend_of(struct cs_context *c);

/** The front end's per-context data (c->backend_data under an emulating backend). */
struct cs_emu_context;
struct cs_emu_context *cs_emu(struct cs_context *c);
/** Per-context data slots: the backend's own, and the geometry half's. */
void **cs_emu_backend_data(struct cs_context *c);
void **cs_emu_geom_data(struct cs_context *c);

/** Host segments and the API half's immediate commands (asked of emu_lists.c by emu-api).
 * A command that is never compiled (GetTexImage, GetTexLevelParameter, TexStorage2D on Mesa,
 * ...) but must bind a face's host texture for a moment would, while a host segment is open,
 * have that bind compiled instead of executed.  The API half brackets such host calls with
 * these: suspend ends the open host segment, resume opens the next one (emu_lists.c has both
 * halves already: rec_flush and seg_open).  Calls nest.  Without a list being compiled they do
 * nothing; emu.c has no-op weak defaults until emu_lists.c defines them. */
void cs_emu_lists_suspend(struct cs_context *c);
void cs_emu_lists_resume(struct cs_context *c);
