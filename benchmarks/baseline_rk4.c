/* baseline_rk4.c: the loop of tilldyn.core.rk4.integrate, written plainly in C for one case.
 *
 * The case is the preset paper-goriachkin in its modified variant: the relay traction law
 * (paper eqs. 11-12) against two resistance terms,
 *   tyre friction  (M + m) g phi H(v)                  (paper eq. 5)
 *   Goriachkin     (mu m g + k S) H(v) + eps S v^2     (paper eq. 7)
 * with H(0) = 0. The stage structure, the recording of every step (x, v, and the traction
 * and per-term resistance each step applied, its stages weighted as RK4 weights them) and
 * the flush of subnormal speeds are those of the numba kernel, operation for operation, so
 * both give the same numbers;
 * benchmarks/bench_kernel.py checks that they do.
 *
 * Only the loop is specialised to this case (two terms, fixed gates, v^2 without pow): that
 * is what a hand-written baseline would do, and the numba kernel's generality is what the
 * comparison prices.
 *
 * Build:  gcc -O2 -o baseline_rk4 baseline_rk4.c -lm
 * Run:    baseline_rk4 REPEATS h N mass alpha beta gamma v_min t_max c L R_s C_tyre C_gor epsS
 *   h [s], mass [kg], alpha [1/s], gamma [Hz], v_min [m/s], t_max [s], L [m], R_s [N],
 *   C_tyre and C_gor the static parts [N], epsS the v^2 coefficient eps S [N s^2/m^2].
 * Prints one "time <seconds>" line per repeat, then the final state and the sums of the
 * recorded arrays (so the checker can compare every output).
 */
#define _POSIX_C_SOURCE 199309L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define N_TERMS 2
#define PI 3.141592653589793 /* math.pi */

/* Classic RK4: stage offsets and weights. */
static const double NODE[4] = {0.0, 0.5, 0.5, 1.0};
static const double WEIGHT[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};

typedef struct {
    double h;
    long N;
    double mass;
    double alpha, beta, gamma, v_min, t_max, c, L, R_s; /* relay law */
    double C_tyre, C_gor, epsS;                          /* the two terms */
} Case;

/* The relay traction law F_t [N], paper eqs. (11)-(12). */
static double relay(const Case *p, double t, double x, double v)
{
    if (x > p->L)
        return 0.0;
    if (v <= p->v_min)
        return p->alpha * p->R_s * t;
    if (t < p->c * p->t_max)
        return (1.0 + p->beta * sin(2.0 * PI * p->gamma * t)) * p->R_s;
    return 0.0;
}

/* N steps from rest, recording every step; returns the steps taken, as the kernel does.
 * noinline: each repeat must run the whole loop as one call, like the numba kernel. */
static __attribute__((noinline)) long
integrate(const Case *p, double *x_out, double *v_out, double *F_out, double *R_out)
{
    const double h = p->h;
    const long N = p->N;
    double x = 0.0, v = 0.0;
    for (long k = 0; k <= N; k++) {
        double t = k * h;
        x_out[k] = x;
        v_out[k] = v;
        F_out[k] = 0.0;
        R_out[N_TERMS * k] = 0.0;
        R_out[N_TERMS * k + 1] = 0.0;
        double dx = 0.0, dv = 0.0;
        double ts = t, xs = x, vs = v;
        for (int s = 0; s < 4; s++) {
            /* the last state is recorded (stage 0, in full), not stepped */
            double weight = k == N ? 1.0 : WEIGHT[s];
            double F = relay(p, ts, xs, vs);
            /* The static parts gated by H(v), H(0) = 0; the dynamic part eps S v^2 is not. */
            double tyre = vs > 0.0 ? p->C_tyre : 0.0;
            double gor = (vs > 0.0 ? p->C_gor : 0.0) + p->epsS * (vs * vs);
            R_out[N_TERMS * k] += weight * tyre;
            R_out[N_TERMS * k + 1] += weight * gor;
            double R = tyre + gor;
            F_out[k] += weight * F;
            if (k == N)
                return N;
            double a = (F - R) / p->mass;
            dx += weight * vs;
            dv += weight * a;
            if (s < 3) {
                ts = t + NODE[s + 1] * h;
                xs = x + NODE[s + 1] * h * vs;
                vs = v + NODE[s + 1] * h * a;
            }
        }
        x += h * dx;
        v += h * dv;
        if (fabs(v) < 1e-300)
            v = 0.0; /* subnormal speeds slow every operation a hundredfold */
        if (!(isfinite(x) && isfinite(v))) {
            x_out[k + 1] = x;
            v_out[k + 1] = v;
            return k + 1;
        }
    }
    return N;
}

static double seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return now.tv_sec + 1e-9 * now.tv_nsec;
}

static double sum(const double *a, long n)
{
    double total = 0.0;
    for (long i = 0; i < n; i++)
        total += a[i];
    return total;
}

int main(int argc, char **argv)
{
    if (argc != 16) {
        fprintf(stderr, "usage: %s REPEATS h N mass alpha beta gamma v_min t_max c L R_s "
                        "C_tyre C_gor epsS\n", argv[0]);
        return 2;
    }
    int repeats = atoi(argv[1]);
    Case p;
    double *fields[] = {&p.h, NULL, &p.mass, &p.alpha, &p.beta, &p.gamma, &p.v_min,
                        &p.t_max, &p.c, &p.L, &p.R_s, &p.C_tyre, &p.C_gor, &p.epsS};
    for (int i = 0; i < 14; i++)
        if (fields[i])
            *fields[i] = strtod(argv[i + 2], NULL);
    p.N = atol(argv[3]);

    long N = p.N;
    double *x_out = malloc((N + 1) * sizeof *x_out);
    double *v_out = malloc((N + 1) * sizeof *v_out);
    double *F_out = malloc((N + 1) * sizeof *F_out);
    double *R_out = malloc(N_TERMS * (N + 1) * sizeof *R_out);
    if (!x_out || !v_out || !F_out || !R_out) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }

    /* One untimed call first, as the numba side does: it touches the output pages. */
    long done = 0;
    for (int r = -1; r < repeats; r++) {
        double start = seconds();
        done = integrate(&p, x_out, v_out, F_out, R_out);
        double stop = seconds();
        if (r >= 0)
            printf("time %.9f\n", stop - start);
    }
    printf("done %ld\n", done);
    printf("x %.17g\n", x_out[done]);
    printf("v %.17g\n", v_out[done]);
    printf("sums %.17g %.17g %.17g %.17g\n", sum(x_out, N + 1), sum(v_out, N + 1),
           sum(F_out, N + 1), sum(R_out, N_TERMS * (N + 1)));
    free(x_out);
    free(v_out);
    free(F_out);
    free(R_out);
    return 0;
}
