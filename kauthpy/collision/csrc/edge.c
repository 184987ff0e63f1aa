/* The rows of an edge, interpolated as the motion checker does (space.Layout.interp_array, bit for
 * bit: built with -ffp-contract=off), their bounds and their verdicts. */
#include "fastcheck.h"

/* Per quaternion of an edge (4 columns of quats): q1[4], q2[4], theta, 1 / sin theta, sign of s1,
 * as space.Layout.interp_array sets its slerp up (within qeps of parallel: no slerp). */
static void slerp_setup(const double *a, const double *b, const int *quats, Py_ssize_t nq, double qeps,
                        double Q[][11]) {
    for (Py_ssize_t g = 0; g < nq; g++) {
        double *q = Q[g];
        for (int i = 0; i < 4; i++) { q[i] = a[quats[4*g + i]]; q[4 + i] = b[quats[4*g + i]]; }
        double dq = q[0] * q[4] + q[1] * q[5] + q[2] * q[6] + q[3] * q[7];
        double adq = fabs(dq);
        q[8] = adq > 1.0 - qeps ? 0.0 : acos(adq);
        q[9] = q[8] > DBL_EPSILON ? 1.0 / sin(q[8]) : 0.0;
        q[10] = dq < 0 ? -1.0 : 1.0;
    }
}

/* The edge's row at fraction t, bit for bit Layout.interp_array's: a + (b - a) t, then the slerps. */
static void edge_row(const double *a, const double *b, Py_ssize_t d, double t, const int *quats, Py_ssize_t nq,
                     double Q[][11], double *row) {
    for (Py_ssize_t j = 0; j < d; j++) row[j] = a[j] + (b[j] - a[j]) * t;
    for (Py_ssize_t g = 0; g < nq; g++) {
        const double *q = Q[g];
        if (q[8] > DBL_EPSILON) {
            double s0 = sin((1.0 - t) * q[8]), s1 = sin(t * q[8]);
            if (q[10] < 0) s1 = -s1;
            for (int i = 0; i < 4; i++) row[quats[4*g + i]] = (q[i] * s0 + q[4 + i] * s1) * q[9];
        } else {
            for (int i = 0; i < 4; i++) row[quats[4*g + i]] = q[i];
        }
    }
}

/* The edge's row at fraction t. */
void fc_edge_row_at(const double *a, const double *b, Py_ssize_t d, double t, const int *quats, Py_ssize_t nq,
                    double qeps, double *row) {
    double Q[64][11];
    slerp_setup(a, b, quats, nq, qeps, Q);
    edge_row(a, b, d, t, quats, nq, Q, row);
}

/* The codes of the edge's rows at the fractions ts[m] (see between in module.c) into codes; how many
 * were written, or -1 with a Python exception.  nq <= 64. */
Py_ssize_t fc_edge_codes(Checker *c, const double *a, const double *b, Py_ssize_t d, const double *ts, Py_ssize_t m,
                         const int *cols, const double *L, const double *H, Py_ssize_t nk, const int *quats,
                         Py_ssize_t nq, double qeps, char *codes) {
    double Q[64][11];                 /* per quaternion: q1[4], q2[4], theta, d, sign of s1 */
    double row[1024];
    slerp_setup(a, b, quats, nq, qeps, Q);
    Py_ssize_t n = 0;
    for (; n < m; n++) {
        edge_row(a, b, d, ts[n], quats, nq, Q, row);
        int bad = 0;
        for (Py_ssize_t j = 0; j < nk && !bad; j++) {
            double x = row[cols[j]];
            bad = x - DBL_EPSILON > H[j] || x + DBL_EPSILON < L[j] || !isfinite(x);
        }
        for (Py_ssize_t g = 0; g < nq && !bad; g++) {  /* Layout.in_bounds_rows on a quaternion */
            const int *qi = quats + 4 * g;
            double n2 = row[qi[0]] * row[qi[0]] + row[qi[1]] * row[qi[1]] + row[qi[2]] * row[qi[2]]
                        + row[qi[3]] * row[qi[3]];
            double norm = fabs(n2 - 1.0) > DBL_EPSILON ? sqrt(n2) : 1.0;
            bad = !(fabs(norm - 1.0) < qeps);
        }
        if (bad) { codes[n++] = 3; break; }
        if (fc_place_values(c, row, d) < 0) return -1;
        int v = fc_decide(c);
        codes[n] = (char)(v < 0 ? 2 : v);
        if (v == 0) { n++; break; }
    }
    return n;
}
