/* SPDX-License-Identifier: MIT */
/** \file emu_internal.h — what emu.c, emu_api*.c and emu_plan.c share and nobody else sees.
 *
 * The emulating front end's per-context record (struct cs_emu_context), its per-share-group
 * record (names, deferred deletions), the private extension of struct cs_emu_texture, and the
 * one helper every face operation goes through: "run this on face f's host 2D texture".
 */
#pragma once

#include "emu.h"
#include "cs_core.h"

#include <GL/glext.h>

/* Proxy levels the layer keeps (a 2^31 texture has 32 levels). */
#define EMU_PROXY_LEVELS CS_MAX_TEXTURE_LEVELS

/* ---------------------------------------------------------------------------------------- */
/* Texture objects */

/** cs_texture.emu points at one of these; `pub` first, so it is also the public struct. */
struct emu_tex {
    struct cs_emu_texture pub;
    GLenum host_target;       /* what the host objects were made for (0: none made yet) */
};

static inline struct emu_tex *emu_tex_of(const struct cs_texture *t)
{
    return t ? (struct emu_tex *)t->emu : NULL;
}

/** Release a texture's host objects and emulation data (context current, or host_ok false:
 * memory only). */
void emu_texture_release(struct cs_context *c, struct cs_texture *t, bool host_ok);

/* ---------------------------------------------------------------------------------------- */
/* Share groups: what the front end keeps per group (guarded by cs_share.lock). */

struct emu_share {
    struct cs_share *share;
    int refs;                        /* emulating contexts using it */
    GLuint max_name;                 /* highest program texture name ever used */
    struct cs_texture **zombies;     /* deleted by name, still bound somewhere: host objects kept */
    size_t nzombies, zcap;
    struct emu_share *next;
};

/** A texture name came into use (GenTextures, or BindTexture of a never-generated name). */
void emu_share_name_used(struct cs_emu_context *e, GLuint name);
/** Keep t's host objects until no context holds it (takes over the table's reference). */
void emu_share_add_zombie(struct cs_context *c, struct cs_texture *t);
/** Free the host objects of deleted textures nobody holds any more. */
void emu_share_reap(struct cs_context *c);

/* ---------------------------------------------------------------------------------------- */
/* Proxy state: PROXY_TEXTURE_CUBE_MAP is the layer's; answering its queries replays the
 * accepted command onto the host's PROXY_TEXTURE_2D, which is then put back as the program
 * left it (the program's own PROXY_TEXTURE_2D commands are recorded for that). */

enum emu_proxy_kind { EMU_PROXY_NONE, EMU_PROXY_IMAGE, EMU_PROXY_COMPRESSED, EMU_PROXY_STORAGE };

struct emu_proxy_cmd {
    enum emu_proxy_kind kind;
    GLint level;                     /* IMAGE/COMPRESSED: the level; STORAGE: levels */
    GLint internal_format;
    GLsizei width, height;
    GLint border;
    GLenum format, type;             /* IMAGE */
    GLsizei image_size;              /* COMPRESSED */
    unsigned seq;
};

struct emu_proxy {
    struct emu_proxy_cmd cube[EMU_PROXY_LEVELS];   /* accepted per level (NONE: cleared) */
    struct emu_proxy_cmd prog2d[EMU_PROXY_LEVELS]; /* the program's last PROXY_2D per level */
    struct emu_proxy_cmd prog2d_storage;           /* ... and its last PROXY_2D TexStorage */
    unsigned seq;
};

/* ---------------------------------------------------------------------------------------- */
/* The per-context record */

struct cs_emu_context {
    const struct cs_emu_backend *backend;
    void *backend_data;
    void *geom_data;
    struct emu_share *share;

    /* Limits, learnt at attach. */
    unsigned ff_units;               /* units with fixed-function enables and texgen */
    unsigned max_units;              /* glActiveTexture accepts TEXTURE0 .. TEXTURE0 + this - 1 */
    int max_texture_size;
    int max_cube_size;               /* our MAX_CUBE_MAP_TEXTURE_SIZE */
    bool npot;
    bool glsl;                       /* the host has GL 2.0 programs */

    /* Layer-only state. */
    bool seamless;                   /* TEXTURE_CUBE_MAP_SEAMLESS: recorded, not applied */
    /* Per shadow attribute frame (same index): the parameters of the cube objects bound when
     * glPushAttrib(TEXTURE_BIT) ran (emu_api_param.c), NULL for a frame without it. */
    struct emu_param_frame *param_frame[CS_MAX_ATTRIB_DEPTH];
    struct cs_texture **cube_hi;     /* cube bindings of units CS_MAX_UNITS .. max_units - 1 */
    struct emu_proxy proxy;
    GLuint glsl_checked;             /* last program object looked at for samplerCube */

    /* The API half's immediate hooks, called by the display-list wrappers (emu_api_lists.c). */
    struct cs_dispatch now;

    /* Plan cache (emu_plan.c). */
    bool plan_valid;
    bool plan_none;                  /* nothing to emulate at plan_serial/plan_generation */
    bool plan_cube_enabled;          /* the answer depends on completeness (generation) */
    unsigned plan_serial, plan_generation;

    /* Between cs_emu_host_begin and cs_emu_host_end. */
    unsigned host_unit;              /* the host's active unit as we left it */
    GLint saved_matrix_mode, saved_client_unit;
    unsigned bound_mask;             /* units whose host 2D binding we changed */
    bool in_host_draw;
};

/** The program's active unit record in the shadow, or NULL beyond CS_MAX_UNITS. */
static inline struct cs_unit *emu_active_unit(struct cs_context *c)
{
    return c->st.active_unit < CS_MAX_UNITS ? &c->st.unit[c->st.active_unit] : NULL;
}

/** The cube map bound to unit u (the context's default when none is). */
struct cs_texture *emu_cube_of_unit(struct cs_context *c, unsigned u);

/** The host name standing for texture t (1D/2D/3D; 0 for the defaults). */
GLuint emu_host_name(struct cs_context *c, struct cs_texture *t);

/** The host name now bound to the host's GL_TEXTURE_2D of the active unit for the program. */
GLuint emu_program_2d(struct cs_context *c);

/** Run fn once per face in `faces` (a mask) with that face's host texture bound to the host's
 * GL_TEXTURE_2D of the active unit; the program's binding is restored after.  fn returns false
 * to stop.  Host state changes are bracketed by cs_emu_lists_suspend/resume. */
typedef bool (*emu_face_fn)(struct cs_context *c, int face, void *arg);
void emu_with_faces(struct cs_context *c, const struct cs_emu_texture *e, unsigned faces,
                    emu_face_fn fn, void *arg);

/** The texture object a program name names: bound at least once (GL 1.3, 3.8.12: names from
 * GenTextures "acquire texture state and a dimensionality only when they are first bound"),
 * or NULL.  Share lock held. */
struct cs_texture *emu_texture_object(struct cs_context *c, GLuint name);

/** The shadow's images of t as src/core reads them (img is the storage for desc). */
void emu_tex_desc(const struct cs_texture *t, struct cs_tex_image img[6][CS_MAX_LEVELS],
                  struct cs_tex_desc *desc);

/** One `cubeshim: error:` line: GLSL cannot sample an emulated cube map. */
void cs_emu_glsl_error(void);

/** The program name of a host texture (face host names give their cube map); 0 if none. */
GLuint emu_program_name_of_host(struct cs_context *c, GLuint host, int *face);

/** Which cube-map enumerants a target is: a face (0..5), the whole cube map, the cube proxy,
 * cube map arrays.  The host must never see any of them. */
enum emu_cube_enum { EMU_NOT_CUBE, EMU_CUBE_FACE, EMU_CUBE_MAP, EMU_CUBE_PROXY, EMU_CUBE_ARRAY };
enum emu_cube_enum emu_cube_enum_of(GLenum target, int *face);

/** Raise a GL error the layer answers for, with GL's one error flag: an error the host already
 * holds comes first, and (emu_api.c's glGetError) none raised after it is recorded. */
void emu_error(struct cs_context *c, GLenum err, const char *caller);

/** Limits for src/core's TexImage validation. */
void emu_tex_limits(const struct cs_emu_context *e, struct cs_tex_limits *lim);

/** glPushAttrib: save the parameters of the cube objects bound on the units into the shadow's
 * newest attribute frame (call after the shadow pushed it; share lock not held). */
void emu_cube_params_push(struct cs_context *c, GLbitfield mask);
/** glPopAttrib: restore them from the shadow's newest frame (call before the shadow pops it). */
void emu_cube_params_pop(struct cs_context *c);
/** The top frame's saved cube bindings of the units beyond the shadow's (NULL: none);
 * *n of them, entries may be replaced (the frame holds a reference to each). */
struct cs_texture **emu_cube_params_hi(struct cs_context *c, unsigned *n);
/** The top frame's saved parameters of cube `from` go to `to` when it is popped. */
void emu_cube_params_retarget(struct cs_context *c, const struct cs_texture *from,
                              struct cs_texture *to);
/** Context teardown: free the frames left. */
void emu_cube_params_free(struct cs_context *c);
/** The parameters glPushAttrib(TEXTURE_BIT) saves, copied from host texture `from` to `to` of
 * `target` on the active unit; `to` is left bound. */
void emu_copy_tex_params(struct cs_context *c, GLenum target, GLuint from, GLuint to);
/** A cube's face textures were just made: what glPushAttrib would save is the initial state. */
void emu_cube_params_fresh(struct cs_emu_texture *x);

/** A cube map's images or parameters changed: bump the serials, tell the backend. */
void emu_cube_changed(struct cs_context *c, struct cs_texture *t);

/** Point the slots of commands a display list compiles at wrappers that record them while the
 * program compiles one (emu_api_lists.c); the slots' immediate hooks are kept in `now`. */
void emu_api_lists_install(struct cs_context *c, struct cs_dispatch *d);

/** The cube map bound to the active unit, with its face textures (NULL: out of memory; share
 * lock held). */
struct cs_texture *emu_bound_cube(struct cs_context *c, struct cs_emu_texture **x);
/** EXT_texture_cube_map, 3.8.1: levels 0 through k exist, "where k is the log base 2 of
 * MAX_CUBE_MAP_TEXTURE_EXT". */
bool emu_cube_level_ok(struct cs_context *c, GLint level);
void emu_oom(struct cs_context *c, const char *caller);

/** Install the hooks of images (emu_api_image.c) and of parameters, storage, mipmaps, guards
 * and framebuffer attachments (emu_api_param.c). */
void emu_api_image_install(struct cs_context *c, struct cs_dispatch *d);
void emu_api_param_install(struct cs_context *c, struct cs_dispatch *d);

/** Answer a PROXY_TEXTURE_CUBE_MAP command (src/core's verdict `core_ok` and the host's on one
 * face as a 2D texture) and record it. */
void emu_proxy_cube(struct cs_context *c, const struct emu_proxy_cmd *cmd, bool core_ok);
/** Restore the host's PROXY_TEXTURE_2D level (all levels for level < 0) as the program left it. */
void emu_proxy2d_restore(struct cs_context *c, int level);
/** Record a PROXY_TEXTURE_2D command of the program's (after it was forwarded). */
void emu_proxy2d_record(struct cs_context *c, const struct emu_proxy_cmd *cmd);
/** Issue a proxy command onto the host's PROXY_TEXTURE_2D (a NONE command at `level` issues a
 * request the host must refuse, which clears that level). */
void emu_proxy2d_issue(struct cs_context *c, const struct emu_proxy_cmd *cmd, int level);
