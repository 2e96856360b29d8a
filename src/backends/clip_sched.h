/* SPDX-License-Identifier: MIT */
/** \file clip_sched.h — where llvmpipe's rasterizer threads run while the clip backend builds a large draw (pure POSIX, no GL calls).
 *
 * llvmpipe rasterizes in threads of its own ("llvmpipe-0", "llvmpipe-1", ...: one per CPU), which
 * meet at a barrier at the start and the end of every scene.  clip builds a large draw on the
 * program's thread and hands it to the host in parts, each flushed so that it is rasterized
 * while the next one is built (clip.c, "parts").  Measured with `perf sched` on the 2-CPU
 * machine (Linux 6.18, turning 64x64 sphere, arrays): left to the kernel, a rasterizer thread
 * woken while the program's thread runs is queued behind it on that thread's CPU (its previous
 * CPU, or the waker's) and waits there up to a scheduler tick; its partner waits for it at the
 * barrier, so the other CPU idles.  The rasterizer threads were runnable but not running for
 * ~1.5 ms of each ~5 ms frame, and for ~40% of the time the program's thread ran with the other
 * CPU idle.
 *
 * So, while a large draw is built, the program's thread is kept on the CPU it is on and the
 * rasterizer threads on the others (they never wait behind it), and afterwards the program's
 * thread gets its own CPUs back and the rasterizer threads one CPU each, so that what is left
 * of the frame is rasterized on all of them.  This changes where threads run, never what is
 * drawn.  Only for a host whose renderer is llvmpipe and only with two CPUs or more allowed;
 * CUBESHIM_CLIP_PIN=0 turns it off. */
#pragma once

#include <stdbool.h>
#include <sched.h>
#include <sys/types.h>

#define CLIP_SCHED_MAX_THREADS 64

struct clip_sched {
    bool on;
    bool pinned;                          /* between clip_sched_build and clip_sched_tail */
    cpu_set_t allowed;                    /* the GL thread's own CPUs (read at each build) */
    int cpus[CPU_SETSIZE], ncpus;         /* those, in order */
    pid_t tid[CLIP_SCHED_MAX_THREADS];    /* the rasterizer threads, by their number */
    int nthreads;
};

/** Find the rasterizer threads of a host whose GL_RENDERER is `renderer` (NULL: unknown), from
 * the calling thread (the program's GL thread); s->on says whether there is anything to do. */
void clip_sched_attach(struct clip_sched *s, const char *renderer);

/** A large draw is built from now on: this thread stays on its CPU, the rasterizer threads
 * go to the others. */
void clip_sched_build(struct clip_sched *s);

/** The build is done: this thread back on its own CPUs, each rasterizer thread on one. */
void clip_sched_tail(struct clip_sched *s);
