/* SPDX-License-Identifier: MIT */
/** \file clip_sched.c — where llvmpipe's rasterizer threads run while the clip backend builds a large draw; see clip_sched.h. */
#include "clip_sched.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The number N of a thread named "llvmpipe-N" (tid as in /proc/self/task), or -1. */
static int rasterizer_number(const char *tid)
{
    char path[64], comm[32] = "";
    snprintf(path, sizeof path, "/proc/self/task/%.20s/comm", tid);
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    bool ok = fgets(comm, sizeof comm, f) != NULL;
    fclose(f);
    char *end;
    long n = ok && !strncmp(comm, "llvmpipe-", 9) ? strtol(comm + 9, &end, 10) : -1;
    return n >= 0 && n < CLIP_SCHED_MAX_THREADS && (*end == '\n' || *end == 0) ? (int)n : -1;
}

static void find_threads(struct clip_sched *s)
{
    s->nthreads = 0;
    DIR *d = opendir("/proc/self/task");
    if (!d)
        return;
    pid_t by_number[CLIP_SCHED_MAX_THREADS] = { 0 };
    int top = -1;
    for (struct dirent *e; (e = readdir(d));) {
        int n = e->d_name[0] == '.' ? -1 : rasterizer_number(e->d_name);
        if (n >= 0 && !by_number[n]) {
            by_number[n] = (pid_t)atoi(e->d_name);
            top = n > top ? n : top;
        }
    }
    closedir(d);
    for (int n = 0; n <= top; n++)
        if (by_number[n])
            s->tid[s->nthreads++] = by_number[n];
}

/* The calling thread's CPUs into s->allowed and s->cpus; false when they cannot be read. */
static bool read_allowed(struct clip_sched *s)
{
    if (sched_getaffinity(0, sizeof s->allowed, &s->allowed) != 0)
        return false;
    s->ncpus = 0;
    for (int cpu = 0; cpu < CPU_SETSIZE; cpu++)
        if (CPU_ISSET(cpu, &s->allowed))
            s->cpus[s->ncpus++] = cpu;
    return true;
}

void clip_sched_attach(struct clip_sched *s, const char *renderer)
{
    memset(s, 0, sizeof *s);
    const char *e = getenv("CUBESHIM_CLIP_PIN");
    if ((e && !strcmp(e, "0")) || !renderer || !strstr(renderer, "llvmpipe"))
        return;
    if (!read_allowed(s) || s->ncpus < 2)
        return;                           /* one CPU: nowhere else to go */
    find_threads(s);
    s->on = s->nthreads > 0;
}

/* Set a rasterizer thread's CPUs; a thread that is gone (its context destroyed) ends it all. */
static void set_thread(struct clip_sched *s, int k, const cpu_set_t *set)
{
    if (sched_setaffinity(s->tid[k], sizeof *set, set) != 0 && errno == ESRCH)
        s->on = false;
}

void clip_sched_build(struct clip_sched *s)
{
    if (!s->on || s->pinned)
        return;
    /* The thread's CPUs as they are now (the program may have changed them): what the tail
     * gives back. */
    int cpu = sched_getcpu();
    if (!read_allowed(s) || s->ncpus < 2 || cpu < 0 || cpu >= CPU_SETSIZE ||
        !CPU_ISSET(cpu, &s->allowed))
        return;
    cpu_set_t here, others = s->allowed;
    CPU_ZERO(&here);
    CPU_SET(cpu, &here);
    CPU_CLR(cpu, &others);
    if (sched_setaffinity(0, sizeof here, &here) != 0)
        return;
    s->pinned = true;
    for (int k = 0; k < s->nthreads && s->on; k++)
        set_thread(s, k, &others);
}

void clip_sched_tail(struct clip_sched *s)
{
    if (!s->pinned)
        return;
    s->pinned = false;
    sched_setaffinity(0, sizeof s->allowed, &s->allowed);
    for (int k = 0; k < s->nthreads && s->on; k++) {
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(s->cpus[k % s->ncpus], &one);
        set_thread(s, k, &one);
    }
}
