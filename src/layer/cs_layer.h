/* SPDX-License-Identifier: MIT */
/** \file cs_layer.h — the interposer's internals: contexts, share groups, host access, logging.
 *
 * Every thread has a current dispatch (cs_cur, generated) and a current context (cs_tls_ctx).
 * A context owns a struct cs_dispatch whose slots its backend points either at the host or at
 * a hook; the exported gl* forwarders call through cs_cur, so switching context is switching
 * one pointer.  Until a thread's context is known, cs_cur is the lazy table, whose entries look
 * for a current context through glXGetCurrentContext/eglGetCurrentContext/
 * OSMesaGetCurrentContext (a program may have made it current through a path we never saw).
 */
#pragma once

#include "gl_dispatch_generated.h"
#include "shadow.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>

#define CS_EXPORT __attribute__((visibility("default")))

/* ------------------------------------------------------------------------------------------ */
/* Window systems */

enum cs_wsi { CS_WSI_GLX, CS_WSI_EGL, CS_WSI_OSMESA, CS_WSI_COUNT };

extern const char *const cs_wsi_names[CS_WSI_COUNT];

/** The host's GL functions as one window system hands them out (filled once, on first use). */
const struct cs_host *cs_wsi_host(enum cs_wsi wsi);

/** The real (next) definition of a non-GL symbol we also define (dlsym, glXMakeCurrent, ...):
 * tried with RTLD_NEXT, then in each already loaded library of `libs` (NULL-terminated).
 * Never returns a pointer into libcubeshim itself. */
void *cs_real_symbol(const char *name, const char *const *libs);

/** Like cs_real_symbol, but only in the listed (already loaded) libraries. */
void *cs_symbol_in(const char *name, const char *const *libs);

/** True if p points into libcubeshim.so's own mapping (the self-resolution guard). */
bool cs_is_self(const void *p);

/** libc's dlsym and dlopen, reached without our hooks. */
void *cs_real_dlsym(void *handle, const char *name);
void *cs_real_dlopen(const char *file, int flags);
/** libc's dlopen (want_dlopen) or dlsym themselves, for the trampolines. */
void *cs_libc_dl(bool want_dlopen);

/** Library names of each window system and of GL itself, for cs_real_symbol(). */
extern const char *const cs_libs_glx[];
extern const char *const cs_libs_egl[];
extern const char *const cs_libs_osmesa[];
extern const char *const cs_libs_gl[];

/** Our replacement for a window-system entry point (glXMakeCurrent, eglGetProcAddress, ...),
 * or NULL.  The GetProcAddress and dlsym hooks return these beside the gl* forwarders. */
void *cs_wsi_hook_lookup(const char *name);

/** What a GetProcAddress/dlsym hook hands out for `name`: our function, or NULL for "ask the
 * host". */
void *cs_hook_lookup(const char *name);

/* ------------------------------------------------------------------------------------------ */
/* What we learnt about the host, at a context's first MakeCurrent. */

struct cs_host_info {
    int major, minor;           /* GL_VERSION */
    bool gles;                  /* an OpenGL ES context: passed through untouched */
    bool core_profile;          /* no fixed function at all */
    bool ff_cube;               /* fixed-function cube maps work (verified by trying) */
    bool multitexture;          /* glActiveTexture exists and works */
    int ff_units;               /* fixed-function texture units (GL_MAX_TEXTURE_UNITS) */
    int max_units;              /* units glActiveTexture accepts */
    int max_attrib_depth;       /* GL_MAX_ATTRIB_STACK_DEPTH */
    int max_texture_size;
    int max_cube_size;          /* host's, when ff_cube */
    int max_clip_planes;
    bool ext_listed;            /* host already lists GL_EXT_texture_cube_map */
    char renderer[160];
    char version[160];
};

/* ------------------------------------------------------------------------------------------ */
/* Backends (src/backends/): one file each behind this struct. */

struct cs_context;

struct cs_backend {
    const char *name;
    /** Never sends a cube-map enumerant, texgen mode or enable to the host. */
    bool emulates;
    /** Can it run on this host?  If not, `why` says so in one phrase. */
    bool (*usable)(const struct cs_host_info *info, const char **why);
    /** The context is current on this thread and probed: set up and point dispatch slots. */
    void (*attach)(struct cs_context *ctx);
    /** The context is being destroyed (it may not be current; only free memory). */
    void (*detach)(struct cs_context *ctx);
    /** Optional: texture enables may have changed (Enable, PopAttrib, CallList). */
    void (*enables_changed)(struct cs_context *ctx);
};

extern const struct cs_backend cs_backend_native;
extern const struct cs_backend *const cs_backends[];   /* NULL-terminated, DESIGN.md order */

/* ------------------------------------------------------------------------------------------ */
/* Share groups and contexts */

struct cs_share {
    pthread_mutex_t lock;           /* guards textures (and lists) against other contexts */
    struct cs_texture_table textures;
    struct cs_list_table lists;     /* native: shadow of what each display list changes */
    unsigned generation;            /* bumped on any change to a texture's images/parameters */
    int refcount;                   /* contexts using it */
};

struct cs_context {
    enum cs_wsi wsi;
    void *handle;                   /* GLXContext / EGLContext / OSMesaContext */
    void *display;                  /* Display* / EGLDisplay, when there is one */
    struct cs_share *share;
    const struct cs_host *host;
    struct cs_dispatch dispatch;    /* what this context's thread calls through */
    const struct cs_backend *backend;
    void *backend_data;
    struct cs_host_info info;
    bool probed;
    bool destroy_pending;           /* destroyed while current: freed when released */
    pthread_t current_thread;
    bool current;
    GLenum error;                   /* the layer's pending GL error (first one kept) */
    struct cs_state st;             /* per-context shadow state */
    char *extensions;               /* host GL_EXTENSIONS plus ours, built on demand */
    struct cs_context *next;        /* registry chain */
};

/** This thread's current context, or NULL. */
extern __thread struct cs_context *cs_tls_ctx
    __attribute__((tls_model("initial-exec"), visibility("hidden")));

static inline struct cs_context *cs_ctx(void) { return cs_tls_ctx; }

/** Find or create the record for a context handle; `share_handle` (may be NULL) names the
 * context it shares objects with.  Called from the Create*Context hooks. */
struct cs_context *cs_context_created(enum cs_wsi wsi, void *handle, void *display,
                                      void *share_handle);

/** A MakeCurrent succeeded on this thread (handle NULL: released). */
void cs_context_made_current(enum cs_wsi wsi, void *handle, void *display);

/** A Destroy*Context hook: forget the context (now, or when it is no longer current). */
void cs_context_destroyed(enum cs_wsi wsi, void *handle);

/* ---- track.c: hooks that forward to the host and keep the shadow state (native) ---- */

/** Point the tracking slots of `d` at the tracking hooks (and the string slots where the host
 * does not list the extension itself). */
void cs_track_install(struct cs_context *ctx, struct cs_dispatch *d);
/** Apply one shadow operation (recorded into the list being compiled, if any). */
void cs_track_op(struct cs_context *ctx, const struct cs_op *op);
/** Replay what a display list does to the shadow state. */
void cs_track_call_list(struct cs_context *ctx, GLuint list);
/** While compiling: what comes next (track.c, "Segments of a display list"). */
enum cs_segment_kind { CS_SEG_CHANGE, CS_SEG_DRAW };
void cs_track_segment(struct cs_context *ctx, enum cs_segment_kind kind);
/** glCallList / glCallLists, segment by segment; `around(ctx, before)` (may be NULL) is called
 * before and after each segment that draws. */
typedef void (*cs_around_fn)(struct cs_context *ctx, bool before);
void cs_track_call_list_around(struct cs_context *ctx, GLuint list, cs_around_fn around);
void cs_track_call_lists_around(struct cs_context *ctx, GLsizei n, GLenum type,
                                const void *lists, cs_around_fn around);
/** GL_EXTENSIONS with our extension added when the host does not list it. */
const GLubyte *cs_extensions_string(struct cs_context *ctx);
/** glGetString / glGetStringi hooks that add it (every backend installs these when the host
 * does not list the extension itself). */
const GLubyte *GLAPIENTRY cs_track_glGetString(GLenum name);
const GLubyte *GLAPIENTRY cs_track_glGetStringi(GLenum name, GLuint i);
/** The host's GL_NUM_EXTENSIONS. */
GLint cs_host_num_extensions(struct cs_context *ctx);

/** Re-point every host-forwarding slot and let the backend hook what it needs (used when a
 * backend's needs change, e.g. native's per-draw correction switching on). */
void cs_context_install(struct cs_context *ctx);

/* ------------------------------------------------------------------------------------------ */
/* Errors, logging */

/** Record a GL error the layer raises (the first one is kept, as GL does). */
void cs_set_error(struct cs_context *ctx, GLenum err, const char *caller);

/** Read every current value of the host (normal, colours, fog coordinate, edge flag, each
 * unit's texture coordinates), then set them all again (current.c; after glPopAttrib of
 * CURRENT_BIT, Mesa can draw with values from before the pop). */
void cs_host_reissue_current(struct cs_context *ctx);

/** Take the host's pending error into ours (before we issue calls whose errors we inspect). */
void cs_stash_host_error(struct cs_context *ctx);

/** Call-then-check helper: the host's error from the call just made (0 if none); our pending
 * error keeps precedence so the application still sees the first one. */
GLenum cs_host_error_after(struct cs_context *ctx);

/** One `cubeshim: error: ...` line on stderr, at most once per distinct `key`. */
void cs_error_once(const char *key, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/** CUBESHIM_LOG level (0 off, 1 the per-context line, 2 verbose). */
int cs_log_level(void);
void cs_log(int level, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/** Name of a GL enum for messages ("GL_TEXTURE_CUBE_MAP", or "0x8513"). */
const char *cs_enum_name(GLenum e, char buf[16]);
