/* Vectors and rigid transforms of the compiled collision checker (see fastcheck.h). */
#ifndef KAUTHPY_FC_MATH_H
#define KAUTHPY_FC_MATH_H

#include <float.h>
#include <math.h>
#include <string.h>

typedef struct { double R[9]; double t[3]; } Tf;

static inline double dot3(const double *a, const double *b) { return a[0]*b[0] + a[1]*b[1] + a[2]*b[2]; }
static inline void sub3(const double *a, const double *b, double *o) { o[0]=a[0]-b[0]; o[1]=a[1]-b[1]; o[2]=a[2]-b[2]; }
static inline void cross3(const double *a, const double *b, double *o) {
    o[0] = a[1]*b[2] - a[2]*b[1]; o[1] = a[2]*b[0] - a[0]*b[2]; o[2] = a[0]*b[1] - a[1]*b[0];
}
static inline void copy3(const double *a, double *o) { o[0]=a[0]; o[1]=a[1]; o[2]=a[2]; }

static inline void tf_mul(const Tf *a, const Tf *b, Tf *o) {
    const double *A = a->R, *B = b->R;
    double R[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R[3*i+j] = A[3*i]*B[j] + A[3*i+1]*B[3+j] + A[3*i+2]*B[6+j];
    double t[3];
    for (int i = 0; i < 3; i++) t[i] = A[3*i]*b->t[0] + A[3*i+1]*b->t[1] + A[3*i+2]*b->t[2] + a->t[i];
    memcpy(o->R, R, sizeof R);
    memcpy(o->t, t, sizeof t);
}

static inline void tf_point(const Tf *a, const double *p, double *o) {
    const double *R = a->R;
    o[0] = R[0]*p[0] + R[1]*p[1] + R[2]*p[2] + a->t[0];
    o[1] = R[3]*p[0] + R[4]*p[1] + R[5]*p[2] + a->t[1];
    o[2] = R[6]*p[0] + R[7]*p[1] + R[8]*p[2] + a->t[2];
}

static inline void tf_from12(const double *m, Tf *o) { memcpy(o->R, m, 9 * sizeof(double)); memcpy(o->t, m + 9, 3 * sizeof(double)); }

static inline void tf_pose(const double *p, Tf *o) {          /* x y z qx qy qz qw */
    double x = p[3], y = p[4], z = p[5], w = p[6];
    double n = sqrt(x*x + y*y + z*z + w*w);
    if (n > 0) { x /= n; y /= n; z /= n; w /= n; }
    double *R = o->R;
    R[0] = 1 - 2*(y*y + z*z); R[1] = 2*(x*y - z*w);     R[2] = 2*(x*z + y*w);
    R[3] = 2*(x*y + z*w);     R[4] = 1 - 2*(x*x + z*z); R[5] = 2*(y*z - x*w);
    R[6] = 2*(x*z - y*w);     R[7] = 2*(y*z + x*w);     R[8] = 1 - 2*(x*x + y*y);
    o->t[0] = p[0]; o->t[1] = p[1]; o->t[2] = p[2];
}

static inline void tf_joint(int kind, const double *axis, double q, Tf *o) {
    double *R = o->R;
    if (kind == 1) {
        double x = axis[0], y = axis[1], z = axis[2], c = cos(q), s = sin(q), C = 1 - c;
        R[0] = c + x*x*C;   R[1] = x*y*C - z*s; R[2] = x*z*C + y*s;
        R[3] = y*x*C + z*s; R[4] = c + y*y*C;   R[5] = y*z*C - x*s;
        R[6] = z*x*C - y*s; R[7] = z*y*C + x*s; R[8] = c + z*z*C;
        o->t[0] = o->t[1] = o->t[2] = 0;
    } else {
        R[0] = R[4] = R[8] = 1; R[1] = R[2] = R[3] = R[5] = R[6] = R[7] = 0;
        o->t[0] = axis[0] * q; o->t[1] = axis[1] * q; o->t[2] = axis[2] * q;
    }
}

static inline double min3(double a, double b, double c) { double m = a < b ? a : b; return m < c ? m : c; }
static inline double max3(double a, double b, double c) { double m = a > b ? a : b; return m > c ? m : c; }

static inline void tri_box(const double *t, double *lo, double *hi) {
    for (int i = 0; i < 3; i++) {
        lo[i] = min3(t[i], t[3 + i], t[6 + i]);
        hi[i] = max3(t[i], t[3 + i], t[6 + i]);
    }
}

static inline int sphere_box(const double *c, double r, const double *lo, const double *hi) {
    double d = 0;
    for (int i = 0; i < 3; i++) {
        double e = c[i] < lo[i] ? lo[i] - c[i] : c[i] > hi[i] ? c[i] - hi[i] : 0;
        d += e * e;
    }
    return d <= r * r;
}

#endif
