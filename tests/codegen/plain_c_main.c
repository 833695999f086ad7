/* A plain C program (no CasADi) calling one generated function through its C API:
 *   cc -DROBOT_HEADER='"ur5.h"' -DFN=jacobian_tool0 -I DIR plain_c_main.c -L DIR -lur5 -lm
 *   prog x1 .. xN    N = the number of input entries, the inputs one after the other
 * prints every output dense, rows x cols entries column-major, one number a line (%.17g). A
 * matrix output holds only its structural nonzeros, in compressed column storage (CCS):
 * FN_sparsity_out(i) says which entries they are. Built and run by tests/test_codegen.cpp. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include ROBOT_HEADER

#ifndef FN
#define FN inverse_dynamics
#endif
#define CAT(a, b) a##b
#define API(f, suffix) CAT(f, suffix)

/* A pattern of CasADi's C API: {rows, cols, colind[0..cols], row[0..nnz-1]} (CCS), or
 * {rows, cols, 1} for a dense one (a CCS colind[0] is 0). */
static casadi_int stored_entries(const casadi_int* sp) {
  return sp[2] == 1 ? sp[0] * sp[1] : sp[2 + sp[1]];
}

/* The nnz values of a pattern scattered into a dense rows x cols array, column-major. */
static void densify(const casadi_int* sp, const double* values, double* dense) {
  const casadi_int rows = sp[0], cols = sp[1];
  if (sp[2] == 1) {
    memcpy(dense, values, sizeof(double) * (size_t)(rows * cols));
    return;
  }
  const casadi_int *colind = sp + 2, *row = sp + 3 + cols;
  memset(dense, 0, sizeof(double) * (size_t)(rows * cols));
  for (casadi_int c = 0; c < cols; ++c)
    for (casadi_int k = colind[c]; k < colind[c + 1]; ++k) dense[row[k] + rows * c] = values[k];
}

int main(int argc, char** argv) {
  const casadi_int n_in = API(FN, _n_in)(), n_out = API(FN, _n_out)();
  casadi_int sz_arg, sz_res, sz_iw, sz_w, n_x = 0;
  API(FN, _work)(&sz_arg, &sz_res, &sz_iw, &sz_w);
  for (casadi_int i = 0; i < n_in; ++i) n_x += stored_entries(API(FN, _sparsity_in)(i));
  if (argc != 1 + n_x) {
    fprintf(stderr, "usage: %s x[%lld]\n", argv[0], (long long)n_x);
    return 2;
  }
  double* x = malloc(sizeof(double) * (size_t)(n_x + 1));
  for (casadi_int i = 0; i < n_x; ++i) x[i] = strtod(argv[1 + i], 0);
  const double** arg = malloc(sizeof(double*) * (size_t)sz_arg);
  double** res = malloc(sizeof(double*) * (size_t)sz_res);
  casadi_int* iw = malloc(sizeof(casadi_int) * (size_t)(sz_iw + 1));
  double* w = malloc(sizeof(double) * (size_t)(sz_w + 1));
  for (casadi_int i = 0, offset = 0; i < n_in; ++i) {
    arg[i] = x + offset;
    offset += stored_entries(API(FN, _sparsity_in)(i));
  }
  for (casadi_int o = 0; o < n_out; ++o)
    res[o] = malloc(sizeof(double) * (size_t)(stored_entries(API(FN, _sparsity_out)(o)) + 1));

  API(FN, _incref)();
  int mem = API(FN, _checkout)();
  int status = FN(arg, res, iw, w, mem);
  API(FN, _release)(mem);
  API(FN, _decref)();
  if (status) return 1;
  for (casadi_int o = 0; o < n_out; ++o) {
    const casadi_int* sp = API(FN, _sparsity_out)(o);
    double* dense = malloc(sizeof(double) * (size_t)(sp[0] * sp[1] + 1));
    densify(sp, res[o], dense);
    for (casadi_int k = 0; k < sp[0] * sp[1]; ++k) printf("%.17g\n", dense[k]);
    free(dense), free(res[o]);
  }
  free(x), free(arg), free(res), free(iw), free(w);
  return 0;
}
