/* The baseline of bench/batch/bench_batches.py: one function of a generated library called in a
 * plain C loop over N samples, nothing else. Compiled per function against the library:
 *
 *   cc -O2 -DFUNCTION=forward_dynamics -include DIR/ur5.h bare_loop.c -LDIR -lur5 -o loop
 *   loop INPUTS N PASSES [OUTPUTS]
 *
 * INPUTS holds, input after input, N samples of each input's nonzeros (CasADi's order; for the
 * vectors q, v, tau that is numpy's), as float64. The buffers are allocated and the memory
 * checked out before the timing; each sample points the arguments at its own inputs and
 * outputs (no copies). Prints one JSON line with the time of each pass, in ns per sample;
 * OUTPUTS, where given, receives the last pass's outputs (output after output, N samples of
 * its nonzeros each) for the script to compare with evaluate_batch. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define CONCAT_(a, b) a##b
#define CONCAT(a, b) CONCAT_(a, b)
#define STRING_(a) #a
#define STRING(a) STRING_(a)
#define API(suffix) CONCAT(FUNCTION, suffix)

static casadi_int nnz(const casadi_int* sp) {
  /* nrow, ncol, then colind[ncol + 1] and row[nnz]; or nrow, ncol, 1 for a dense pattern */
  return sp[2] == 1 ? sp[0] * sp[1] : sp[2 + sp[1]];
}

static double now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return 1e9 * (double)t.tv_sec + (double)t.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: %s INPUTS N PASSES [OUTPUTS]\n", argv[0]);
    return 2;
  }
  const long n = atol(argv[2]), passes = atol(argv[3]);
  const casadi_int n_in = API(_n_in)(), n_out = API(_n_out)();
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  if (API(_work)(&sz_arg, &sz_res, &sz_iw, &sz_w)) return 1;
  const casadi_real** arg = calloc((size_t)(sz_arg > n_in ? sz_arg : n_in), sizeof *arg);
  casadi_real** res = calloc((size_t)(sz_res > n_out ? sz_res : n_out), sizeof *res);
  casadi_int* iw = calloc((size_t)sz_iw + 1, sizeof *iw);
  casadi_real* w = calloc((size_t)sz_w + 1, sizeof *w);
  casadi_real** in = calloc((size_t)n_in, sizeof *in);
  casadi_real** out = calloc((size_t)n_out, sizeof *out);
  casadi_int* in_nnz = calloc((size_t)n_in, sizeof *in_nnz);
  casadi_int* out_nnz = calloc((size_t)n_out, sizeof *out_nnz);
  FILE* file = fopen(argv[1], "rb");
  if (!file) {
    fprintf(stderr, "cannot read %s\n", argv[1]);
    return 1;
  }
  for (casadi_int i = 0; i < n_in; ++i) {
    in_nnz[i] = nnz(API(_sparsity_in)(i));
    in[i] = malloc(sizeof(casadi_real) * (size_t)(in_nnz[i] * n));
    if (fread(in[i], sizeof(casadi_real), (size_t)(in_nnz[i] * n), file) !=
        (size_t)(in_nnz[i] * n)) {
      fprintf(stderr, "%s: too short\n", argv[1]);
      return 1;
    }
  }
  fclose(file);
  for (casadi_int o = 0; o < n_out; ++o) {
    out_nnz[o] = nnz(API(_sparsity_out)(o));
    out[o] = calloc((size_t)(out_nnz[o] * n), sizeof(casadi_real)); /* first pass: page faults */
  }
  API(_incref)();
  const int mem = API(_checkout)();
  printf("{\"function\": \"%s\", \"samples\": %ld, \"ns_per_sample\": [", STRING(FUNCTION), n);
  for (long p = 0; p < passes; ++p) {
    const double start = now_ns();
    for (long s = 0; s < n; ++s) {
      for (casadi_int i = 0; i < n_in; ++i) arg[i] = in[i] + s * in_nnz[i];
      for (casadi_int o = 0; o < n_out; ++o) res[o] = out[o] + s * out_nnz[o];
      if (FUNCTION(arg, res, iw, w, mem)) {
        fprintf(stderr, "%s failed on sample %ld\n", STRING(FUNCTION), s);
        return 1;
      }
    }
    printf("%s%.3f", p ? ", " : "", (now_ns() - start) / (double)n);
  }
  printf("]}\n");
  API(_release)(mem);
  API(_decref)();
  if (argc > 4) {
    FILE* result = fopen(argv[4], "wb");
    for (casadi_int o = 0; o < n_out && result; ++o)
      fwrite(out[o], sizeof(casadi_real), (size_t)(out_nnz[o] * n), result);
    if (!result || fclose(result)) return 1;
  }
  return 0;
}
