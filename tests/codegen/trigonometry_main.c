/* The generated code's inline sin and cos (with_inline_trigonometry, which the test inserts
 * after the include below) against libm's, called as (sin)(x) past the macros: within 1 ulp
 * for |x| < 100 and 2 ulp below 1e5 on random arguments, within 1 ulp of the (tiny) result
 * next to multiples of pi/2, libm's values beyond 1e5, for infinities and NaN. Exit status 0 if
 * so; prints the worst case. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* |ours - libm| in units of the last place of libm's value */
static double ulps(double ours, double reference) {
  if (ours == reference) return 0.0;
  const double ulp = nextafter(fabs(reference), INFINITY) - fabs(reference);
  return fabs(ours - reference) / ulp;
}

static double worst = 0.0, worst_x = 0.0;
static int check(double x, double bound) {
  const double e = fmax(ulps(sin(x), (sin)(x)), ulps(cos(x), (cos)(x)));
  if (e > worst) worst = e, worst_x = x;
  return e <= bound;
}

int main(void) {
  int ok = 1;
  unsigned long state = 20261224;
  for (long i = 0; i < 400000; ++i) {
    state = state * 6364136223846793005UL + 1442695040888963407UL;
    const double u = (double)(state >> 11) / 9007199254740992.0 * 2.0 - 1.0; /* [-1, 1) */
    ok &= check(u * 4.0, 1.0);
    ok &= check(u * 100.0, 1.0);
    ok &= check(u * 99999.0, 2.0);
  }
  for (int k = -2000; k <= 2000; ++k) { /* next to k pi/2, where sin or cos is tiny */
    double x = k * 1.5707963267948966;
    for (int j = 0; j < 20; ++j) x = nextafter(x, -INFINITY);
    for (int j = 0; j < 40; ++j, x = nextafter(x, INFINITY)) ok &= check(x, 1.0);
  }
  const double beyond[] = {1e5, -1e5, 3.7e7, 1e300};
  for (int i = 0; i < 4; ++i)
    ok &= sin(beyond[i]) == (sin)(beyond[i]) && cos(beyond[i]) == (cos)(beyond[i]);
  ok &= isnan(sin(NAN)) && isnan(cos(INFINITY)) && isnan(sin(-INFINITY));
  ok &= sin(0.0) == 0.0 && cos(0.0) == 1.0;
  printf("worst %.3g ulp at x = %.17g\n", worst, worst_x);
  return ok ? 0 : 1;
}
