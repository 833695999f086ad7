/* Calls one generated function from several threads at once, each with its own work arrays
 * and its own checked-out memory, on its own inputs, and checks every result against the same
 * call made alone beforehand (bit for bit: the same code on the same inputs).
 *   cc -pthread -DROBOT_HEADER='"ur5.h"' -I DIR reentrant_main.c -L DIR -lur5 -lm -o prog
 *   prog THREADS CALLS      prints "ok" and exits 0, or names the first mismatch and exits 1
 * Built and run by tests/hostile/test_generate_safety.py. */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include ROBOT_HEADER

#define FN inverse_dynamics
#define CAT(a, b) a##b
#define API(f, suffix) CAT(f, suffix)

static casadi_int nq, nv, sz_arg, sz_res, sz_iw, sz_w;
static int calls;

struct job {
  double *x, *expected; /* inputs q, v, a; the result of the call made alone */
  int mismatches;
};

/* tau = FN(x) with work arrays of this call's own */
static int evaluate(const double* x, double* tau) {
  const double** arg = malloc(sizeof(double*) * (size_t)sz_arg);
  double** res = malloc(sizeof(double*) * (size_t)sz_res);
  casadi_int* iw = malloc(sizeof(casadi_int) * (size_t)(sz_iw + 1));
  double* w = malloc(sizeof(double) * (size_t)(sz_w + 1));
  arg[0] = x, arg[1] = x + nq, arg[2] = x + nq + nv;
  res[0] = tau;
  const int mem = API(FN, _checkout)();
  const int status = FN(arg, res, iw, w, mem);
  API(FN, _release)(mem);
  free(arg), free(res), free(iw), free(w);
  return status;
}

static void* worker(void* p) {
  struct job* job = p;
  double* tau = malloc(sizeof(double) * (size_t)nv);
  for (int c = 0; c < calls; ++c) {
    if (evaluate(job->x, tau) != 0 || memcmp(tau, job->expected, sizeof(double) * (size_t)nv) != 0)
      ++job->mismatches;
  }
  free(tau);
  return 0;
}

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  const int threads = atoi(argv[1]);
  calls = atoi(argv[2]);
  nq = API(FN, _sparsity_in)(0)[0], nv = API(FN, _sparsity_in)(1)[0];
  API(FN, _work)(&sz_arg, &sz_res, &sz_iw, &sz_w);
  API(FN, _incref)();
  struct job* jobs = calloc((size_t)threads, sizeof(struct job));
  pthread_t* ids = malloc(sizeof(pthread_t) * (size_t)threads);
  srand(11);
  for (int t = 0; t < threads; ++t) {
    jobs[t].x = malloc(sizeof(double) * (size_t)(nq + 2 * nv));
    jobs[t].expected = malloc(sizeof(double) * (size_t)nv);
    for (int i = 0; i < nq + 2 * nv; ++i) jobs[t].x[i] = 2.0 * rand() / RAND_MAX - 1.0;
    if (evaluate(jobs[t].x, jobs[t].expected) != 0) return 1;
  }
  for (int t = 0; t < threads; ++t) pthread_create(&ids[t], 0, worker, &jobs[t]);
  int mismatches = 0;
  for (int t = 0; t < threads; ++t) {
    pthread_join(ids[t], 0);
    if (jobs[t].mismatches) fprintf(stderr, "thread %d: %d wrong results\n", t, jobs[t].mismatches);
    mismatches += jobs[t].mismatches;
  }
  API(FN, _decref)();
  if (mismatches) return 1;
  printf("ok\n");
  return 0;
}
