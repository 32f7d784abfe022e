/* The GEMM shapes of one update of each agent, timed through cblas_sgemm, to choose a BLAS
 * by measurement (issue 10). Reference tooling, not part of abq-bench.
 *
 *   gcc -O2 tools/reference/bench_blas_shapes.c -o /tmp/g_openblas -lopenblas        # libopenblas-dev
 *   gcc -O2 tools/reference/bench_blas_shapes.c -o /tmp/g_blis \
 *       /usr/lib/x86_64-linux-gnu/blis-serial/libblis.so.4                  # libblis4-serial
 *   OPENBLAS_NUM_THREADS=1 /tmp/g_openblas; /tmp/g_blis
 *
 * Row-major C = A B + C, best of 3 runs of ~1 GFLOP each; TN/NT = A or B transposed, as in
 * the backward products (x^T dy, dy W^T). */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

void cblas_sgemm(int, int, int, int, int, int, float, const float *, int, const float *, int,
                 float, float *, int);
enum { RowMajor = 101, NoTrans = 111, Trans = 112 };

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

/* Seconds of one m x k x n product (best of 3). */
static double time_one(int m, int k, int n, int ta, int tb) {
    float *a = malloc(4L * m * k), *b = malloc(4L * k * n), *c = malloc(4L * m * n);
    for (long i = 0; i < (long)m * k; i++) a[i] = 0.5f;
    for (long i = 0; i < (long)k * n; i++) b[i] = 0.25f;
    for (long i = 0; i < (long)m * n; i++) c[i] = 0.0f;
    int lda = ta ? m : k, ldb = tb ? k : n;
    long reps = (long)(1e9 / (2.0 * m * k * n)) + 1;
    double best = 1e9;
    for (int r = 0; r < 3; r++) {
        double s = now();
        for (long i = 0; i < reps; i++)
            cblas_sgemm(RowMajor, ta ? Trans : NoTrans, tb ? Trans : NoTrans, m, n, k, 1.0f, a,
                        lda, b, ldb, 1.0f, c, n);
        double e = (now() - s) / reps;
        if (e < best) best = e;
    }
    free(a);
    free(b);
    free(c);
    return best;
}

int main(void) {
    /* m, k, n, A transposed, B transposed */
    static const int shapes[][5] = {
        {1024, 1024, 1024, 0, 0},
        /* branching net, Humanoid: forward (online 128 rows, target 64), x^T dy, dy W^T */
        {128, 376, 256, 0, 0}, {128, 256, 128, 0, 0}, {128, 128, 1152, 0, 0}, {128, 64, 25, 0, 0},
        {64, 376, 256, 0, 0}, {64, 128, 1152, 0, 0}, {64, 64, 25, 0, 0},
        {376, 64, 256, 1, 0}, {256, 64, 128, 1, 0}, {128, 64, 1152, 1, 0}, {64, 64, 25, 1, 0},
        {64, 128, 256, 0, 1}, {64, 1152, 128, 0, 1}, {64, 25, 64, 0, 1},
        /* DDPG/TD3, HalfCheetah, batch 256 */
        {256, 17, 256, 0, 0}, {256, 256, 256, 0, 0}, {256, 256, 128, 0, 0}, {256, 23, 256, 0, 0},
        {17, 256, 256, 1, 0}, {256, 256, 256, 1, 0}, {256, 256, 256, 0, 1},
    };
    for (unsigned i = 0; i < sizeof shapes / sizeof shapes[0]; i++) {
        const int *s = shapes[i];
        double e = time_one(s[0], s[1], s[2], s[3], s[4]);
        printf("%5dx%5dx%5d %c%c %9.2f us %6.1f GFLOP/s\n", s[0], s[1], s[2], s[3] ? 'T' : 'N',
               s[4] ? 'T' : 'N', e * 1e6, 2.0 * s[0] * s[1] * s[2] / e / 1e9);
    }
    return 0;
}
