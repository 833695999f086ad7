// The caller of cg.sh: FN (a CasADi-generated function) called argv[1] times on fixed inputs.
#include <stdio.h>
#include <stdlib.h>
typedef long long casadi_int;
extern int FN(const double** arg, double** res, casadi_int* iw, double* w, int mem);
extern int FN_work(casadi_int*, casadi_int*, casadi_int*, casadi_int*);
extern casadi_int FN_n_in(void);
extern casadi_int FN_n_out(void);
#define CAT_(a, b) a##b
int main(int argc, char** argv) {
  int calls = argc > 1 ? atoi(argv[1]) : 10;
  static double in[8][20000], out[8][200000], w[1000000];
  static casadi_int iw[100000];
  const double* arg[64];
  double* res[64];
  for (int i = 0; i < 8; ++i) {
    for (int k = 0; k < 20000; ++k) in[i][k] = 0.1 + 0.3 * ((k * 7 + i) % 11) / 11.0;
    arg[i] = in[i];
    res[i] = out[i];
  }
  for (int i = 8; i < 64; ++i) {
    arg[i] = 0;
    res[i] = 0;
  }
  double acc = 0;
  for (int c = 0; c < calls; ++c) {
    FN(arg, res, iw, w, 0);
    acc += out[0][0];
  }
  printf("%g\n", acc);
  return 0;
}
