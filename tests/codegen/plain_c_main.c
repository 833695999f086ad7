/* A plain C program (no CasADi) calling the generated inverse_dynamics through its C API:
 *   cc -DROBOT_HEADER='"ur5.h"' -I DIR plain_c_main.c -L DIR -lur5 -lm -o prog
 *   prog q1 .. qnq v1 .. vnv a1 .. anv     prints tau, one number a line (%.17g)
 * Built and run by tests/test_codegen.cpp. */
#include <stdio.h>
#include <stdlib.h>

#include ROBOT_HEADER

#ifndef FN
#define FN inverse_dynamics
#endif
#define CAT(a, b) a##b
#define API(f, suffix) CAT(f, suffix)

int main(int argc, char** argv) {
  const casadi_int* sq = API(FN, _sparsity_in)(0); /* dense column: {rows, cols, ...} */
  const casadi_int* sv = API(FN, _sparsity_in)(1);
  const casadi_int nq = sq[0], nv = sv[0];
  if (API(FN, _n_in)() != 3 || API(FN, _n_out)() != 1 || argc != 1 + nq + 2 * nv) {
    fprintf(stderr, "usage: %s q[%lld] v[%lld] a[%lld]\n", argv[0], (long long)nq, (long long)nv,
            (long long)nv);
    return 2;
  }
  double* x = malloc(sizeof(double) * (size_t)(nq + 2 * nv));
  double* tau = malloc(sizeof(double) * (size_t)nv);
  for (int i = 0; i < nq + 2 * nv; ++i) x[i] = strtod(argv[1 + i], 0);

  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  API(FN, _work)(&sz_arg, &sz_res, &sz_iw, &sz_w);
  const double** arg = malloc(sizeof(double*) * (size_t)sz_arg);
  double** res = malloc(sizeof(double*) * (size_t)sz_res);
  casadi_int* iw = malloc(sizeof(casadi_int) * (size_t)(sz_iw + 1));
  double* w = malloc(sizeof(double) * (size_t)(sz_w + 1));
  arg[0] = x, arg[1] = x + nq, arg[2] = x + nq + nv;
  res[0] = tau;

  API(FN, _incref)();
  int mem = API(FN, _checkout)();
  int status = FN(arg, res, iw, w, mem);
  API(FN, _release)(mem);
  API(FN, _decref)();
  if (status) return 1;
  for (int i = 0; i < nv; ++i) printf("%.17g\n", tau[i]);
  free(x), free(tau), free(arg), free(res), free(iw), free(w);
  return 0;
}
