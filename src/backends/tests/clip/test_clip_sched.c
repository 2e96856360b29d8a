/* SPDX-License-Identifier: MIT */
/** \file test_clip_sched.c — while a large draw is built the GL thread keeps its CPU and threads named like llvmpipe's rasterizers get the others; afterwards each rasterizer one CPU, the GL thread its own CPUs again; nothing for another renderer, or with CUBESHIM_CLIP_PIN=0.
 *
 * The threads here stand in for llvmpipe's: named "llvmpipe-N" as llvmpipe names its own, they
 * sleep until the test ends.  Needs two CPUs or more (else exit 77, skipped). */
#include "clip_sched.h"

#include "check.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/syscall.h>
#include <unistd.h>

#define NTHREADS 3

static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t cond = PTHREAD_COND_INITIALIZER;
static bool quit;
static pid_t tids[NTHREADS];
static int started;

static void *stand_in(void *arg)
{
    int k = (int)(size_t)arg;
    pthread_mutex_lock(&lock);
    tids[k] = (pid_t)syscall(SYS_gettid);
    started++;
    pthread_cond_broadcast(&cond);
    while (!quit)
        pthread_cond_wait(&cond, &lock);
    pthread_mutex_unlock(&lock);
    return NULL;
}

static cpu_set_t affinity(pid_t tid)
{
    cpu_set_t s;
    CPU_ZERO(&s);
    CHECK(sched_getaffinity(tid, sizeof s, &s) == 0, "sched_getaffinity(%d)", (int)tid);
    return s;
}

static bool only(const cpu_set_t *s, int cpu)
{
    return CPU_COUNT(s) == 1 && CPU_ISSET(cpu, s);
}

/* Every thread's CPUs as they were: nothing was changed. */
static void check_untouched(const cpu_set_t *orig, const char *what)
{
    cpu_set_t me = affinity(0);
    CHECK(CPU_EQUAL(&me, orig), "%s: the GL thread's CPUs changed", what);
    for (int k = 0; k < NTHREADS; k++) {
        cpu_set_t t = affinity(tids[k]);
        CHECK(CPU_EQUAL(&t, orig), "%s: rasterizer %d's CPUs changed", what, k);
    }
}

int main(void)
{
    cpu_set_t orig = affinity(0);
    int cpus[CPU_SETSIZE], n = 0;
    for (int c = 0; c < CPU_SETSIZE; c++)
        if (CPU_ISSET(c, &orig))
            cpus[n++] = c;
    if (n < 2) {
        printf("test_clip_sched: one CPU allowed, nothing to place: skipped\n");
        return 77;
    }
    pthread_t th[NTHREADS];
    for (int k = 0; k < NTHREADS; k++) {
        CHECK(pthread_create(&th[k], NULL, stand_in, (void *)(size_t)k) == 0, "pthread_create");
        char name[16];
        /* Numbered out of order, as /proc lists them in no promised order. */
        snprintf(name, sizeof name, "llvmpipe-%d", (k + 1) % NTHREADS);
        pthread_setname_np(th[k], name);
    }
    pthread_mutex_lock(&lock);
    while (started < NTHREADS)
        pthread_cond_wait(&cond, &lock);
    pthread_mutex_unlock(&lock);

    struct clip_sched s;
    /* Not llvmpipe, or turned off: nothing to do, nothing changed. */
    clip_sched_attach(&s, "softpipe");
    CHECK(!s.on, "softpipe has no rasterizer threads to place");
    clip_sched_build(&s);
    clip_sched_tail(&s);
    check_untouched(&orig, "softpipe");
    setenv("CUBESHIM_CLIP_PIN", "0", 1);
    clip_sched_attach(&s, "llvmpipe (LLVM 15.0.6, 256 bits)");
    CHECK(!s.on, "CUBESHIM_CLIP_PIN=0 turns it off");
    clip_sched_build(&s);
    clip_sched_tail(&s);
    check_untouched(&orig, "CUBESHIM_CLIP_PIN=0");
    unsetenv("CUBESHIM_CLIP_PIN");

    clip_sched_attach(&s, "llvmpipe (LLVM 15.0.6, 256 bits)");
    CHECK(s.on && s.nthreads == NTHREADS, "found %d of the %d rasterizer threads", s.nthreads,
          NTHREADS);
    /* By their number: llvmpipe-N is thread (N + NTHREADS - 1) % NTHREADS here. */
    for (int k = 0; k < s.nthreads; k++)
        CHECK(s.tid[k] == tids[(k + NTHREADS - 1) % NTHREADS], "rasterizer %d out of order", k);

    clip_sched_build(&s);
    int cpu = sched_getcpu();
    cpu_set_t me = affinity(0);
    CHECK(only(&me, cpu), "building: the GL thread is kept on its CPU %d", cpu);
    for (int k = 0; k < NTHREADS; k++) {
        cpu_set_t t = affinity(tids[k]), want = orig;
        CPU_CLR(cpu, &want);
        CHECK(CPU_EQUAL(&t, &want), "building: rasterizer thread %d not on every other CPU", k);
    }
    clip_sched_tail(&s);
    me = affinity(0);
    CHECK(CPU_EQUAL(&me, &orig), "after the build: the GL thread's own CPUs again");
    for (int k = 0; k < NTHREADS; k++) {
        cpu_set_t t = affinity(s.tid[k]);
        CHECK(only(&t, cpus[k % n]), "after the build: rasterizer %d on CPU %d alone", k,
              cpus[k % n]);
    }
    clip_sched_tail(&s);                  /* a second tail changes nothing */
    me = affinity(0);
    CHECK(CPU_EQUAL(&me, &orig), "a second tail keeps the GL thread's CPUs");

    /* The program puts its GL thread on one CPU after the context was made: a build keeps
     * that (one CPU: nothing to place), and moves no rasterizer thread. */
    cpu_set_t one_cpu;
    CPU_ZERO(&one_cpu);
    CPU_SET(cpus[n - 1], &one_cpu);
    CHECK(sched_setaffinity(0, sizeof one_cpu, &one_cpu) == 0, "sched_setaffinity");
    clip_sched_build(&s);
    clip_sched_tail(&s);
    me = affinity(0);
    CHECK(CPU_EQUAL(&me, &one_cpu), "the program's own choice of one CPU is kept");
    for (int k = 0; k < NTHREADS; k++) {
        cpu_set_t t = affinity(s.tid[k]);
        CHECK(only(&t, cpus[k % n]), "with the GL thread on one CPU: rasterizer %d not moved", k);
    }
    CHECK(sched_setaffinity(0, sizeof orig, &orig) == 0, "sched_setaffinity");

    /* A rasterizer thread that is gone (its context destroyed) ends the placing. */
    pthread_mutex_lock(&lock);
    quit = true;
    pthread_cond_broadcast(&cond);
    pthread_mutex_unlock(&lock);
    for (int k = 0; k < NTHREADS; k++)
        pthread_join(th[k], NULL);
    clip_sched_build(&s);
    CHECK(!s.on, "a rasterizer thread gone: no more placing");
    clip_sched_tail(&s);
    me = affinity(0);
    CHECK(CPU_EQUAL(&me, &orig), "the GL thread's own CPUs after all");
    return check_done("test_clip_sched");
}
