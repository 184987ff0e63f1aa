/* Compiled collision verdicts for the planners' hot path (see fastcheck.py).
 *
 * One Checker holds robots (kinematic trees of links, each link a set of convex pieces given by
 * their vertices in the link frame), the static obstacles' triangles (world frame, in a bounding
 * volume hierarchy) and the robot piece pairs to test.  verdict(row) places the robots at a Conf
 * row (forward kinematics) and decides every pair with GJK: a piece against the triangles near it
 * (Kautham's FCL semantics: a piece wholly inside a closed obstacle mesh touches no triangle), and
 * the listed piece pairs.  It answers 1 (every pair is farther apart than touch + eps), 0 (some pair
 * is closer than touch - eps, or overlaps by more than eps - touch) or -1 (undecided: some pair is
 * within eps of touching and none collides for sure; the caller then asks its exact world).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <float.h>

#define MAX_ITER 96
#define HILL_MIN 48    /* pieces of more vertices find their support by hill climbing on the hull graph */

typedef struct { double R[9]; double t[3]; } Tf;

typedef struct {
    int robot, link;
    int nv;
    double *v;            /* nv x 3, link frame */
    int *adj_start;       /* nv + 1 */
    int *adj;             /* neighbour vertex indices (hull edges) */
    double c[3], r;       /* bounding sphere, link frame (centred on the vertices' box) */
    double h[3];          /* half extents of the vertices' box, link frame */
    int last;             /* warm start of the support search */
    /* per verdict: */
    double wc[3];         /* sphere centre, world frame */
    double wh[3];         /* half extents of the world box around the link-frame box */
    const Tf *tf;         /* its link's world transform */
} Piece;

typedef struct {
    int nlinks;
    int *parent, *kind;   /* kind: -1 base, 0 fixed, 1 revolute, 2 prismatic, 3 held (fixed, no value) */
    int nq;               /* values in a Conf row after the base pose: the links of kinds 0-2 */
    double *origin;       /* nlinks x 12 (R row-major, then t) */
    double *axis;         /* nlinks x 3 */
    Tf home;
    int se3, start;
    Tf *world;            /* nlinks */
} Robot;

typedef struct { double lo[3], hi[3]; int left, right, first, count; } Node;

typedef struct {
    PyObject_HEAD
    double touch, eps;
    int nrobots; Robot *robots;
    int npieces; Piece *pieces;
    int npairs; int *pairs;          /* 2 x npairs piece indices */
    int ntris; double *tris;         /* ntris x 9, world frame */
    int *order;                      /* BVH leaf order of the triangles */
    double *tbox;                    /* per leaf position: the triangle's box (lo[3], hi[3]) */
    double *normals;                 /* per triangle: its unit normal (0 if degenerate) */
    double *axes;                    /* per pair: the direction that last separated it (or 0) */
    int nnodes; Node *nodes;
    int *stack;
    /* the last pair that collided, tried first: kind 1 piece-triangle, 2 piece pair */
    int hit_kind, hit_a, hit_b;
    long long n_gjk, n_undecided, n_calls;
} Checker;

/* ------------------------------------------------------------------ small vector algebra */

static inline double dot3(const double *a, const double *b) { return a[0]*b[0] + a[1]*b[1] + a[2]*b[2]; }
static inline void sub3(const double *a, const double *b, double *o) { o[0]=a[0]-b[0]; o[1]=a[1]-b[1]; o[2]=a[2]-b[2]; }
static inline void cross3(const double *a, const double *b, double *o) {
    o[0] = a[1]*b[2] - a[2]*b[1]; o[1] = a[2]*b[0] - a[0]*b[2]; o[2] = a[0]*b[1] - a[1]*b[0];
}
static inline void copy3(const double *a, double *o) { o[0]=a[0]; o[1]=a[1]; o[2]=a[2]; }

static void tf_mul(const Tf *a, const Tf *b, Tf *o) {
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

static void tf_from12(const double *m, Tf *o) { memcpy(o->R, m, 9 * sizeof(double)); memcpy(o->t, m + 9, 3 * sizeof(double)); }

static void tf_pose(const double *p, Tf *o) {          /* x y z qx qy qz qw */
    double x = p[3], y = p[4], z = p[5], w = p[6];
    double n = sqrt(x*x + y*y + z*z + w*w);
    if (n > 0) { x /= n; y /= n; z /= n; w /= n; }
    double *R = o->R;
    R[0] = 1 - 2*(y*y + z*z); R[1] = 2*(x*y - z*w);     R[2] = 2*(x*z + y*w);
    R[3] = 2*(x*y + z*w);     R[4] = 1 - 2*(x*x + z*z); R[5] = 2*(y*z - x*w);
    R[6] = 2*(x*z - y*w);     R[7] = 2*(y*z + x*w);     R[8] = 1 - 2*(x*x + y*y);
    o->t[0] = p[0]; o->t[1] = p[1]; o->t[2] = p[2];
}

static void tf_joint(int kind, const double *axis, double q, Tf *o) {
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

/* ------------------------------------------------------------------ support functions */

typedef struct {
    Piece *piece;         /* NULL: a triangle */
    const double *tri;    /* 9 numbers, world frame */
} Shape;

static void support(const Shape *s, const double *d, double *out) {
    if (!s->piece) {
        const double *t = s->tri;
        double a = dot3(d, t), b = dot3(d, t + 3), c = dot3(d, t + 6);
        copy3(a >= b ? (a >= c ? t : t + 6) : (b >= c ? t + 3 : t + 6), out);
        return;
    }
    Piece *p = s->piece;
    const double *R = p->tf->R;
    double dl[3] = { R[0]*d[0] + R[3]*d[1] + R[6]*d[2],
                     R[1]*d[0] + R[4]*d[1] + R[7]*d[2],
                     R[2]*d[0] + R[5]*d[1] + R[8]*d[2] };
    const double *v = p->v;
    int best = p->last;
    double bv = dot3(dl, v + 3*best);
    if (p->nv <= HILL_MIN || !p->adj) {
        for (int i = 0; i < p->nv; i++) {
            double x = dot3(dl, v + 3*i);
            if (x > bv) { bv = x; best = i; }
        }
    } else {                                   /* hill climbing on the hull's vertex graph */
        int moved = 1;
        while (moved) {
            moved = 0;
            int from = best, end = p->adj_start[from + 1];
            for (int k = p->adj_start[from]; k < end; k++) {
                int j = p->adj[k];
                double x = dot3(dl, v + 3*j);
                if (x > bv) { bv = x; best = j; moved = 1; }
            }
        }
    }
    p->last = best;
    tf_point(p->tf, v + 3*best, out);
}

/* ------------------------------------------------------------------ GJK */

/* Closest point to the origin on segment (a, b): sets v, keeps in W the vertices that support it. */
static int closest_segment(double W[4][3], double *v) {
    double ab[3]; sub3(W[1], W[0], ab);
    double den = dot3(ab, ab);
    double t = den > 0 ? -dot3(W[0], ab) / den : 1.0;
    if (t <= 0) { copy3(W[0], v); return 1; }
    if (t >= 1) { copy3(W[1], W[0]); copy3(W[1], v); return 1; }
    for (int i = 0; i < 3; i++) v[i] = W[0][i] + t * ab[i];
    return 2;
}

/* Closest point to the origin on triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5). */
static int closest_triangle(double W[4][3], double *v) {
    double *a = W[0], *b = W[1], *c = W[2];
    double ab[3], ac[3]; sub3(b, a, ab); sub3(c, a, ac);
    double d1 = -dot3(ab, a), d2 = -dot3(ac, a);
    if (d1 <= 0 && d2 <= 0) { copy3(a, v); return 1; }
    double d3 = -dot3(ab, b), d4 = -dot3(ac, b);
    if (d3 >= 0 && d4 <= d3) { copy3(b, W[0]); copy3(b, v); return 1; }
    double vc = d1*d4 - d3*d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0) {
        double t = d1 / (d1 - d3);
        for (int i = 0; i < 3; i++) v[i] = a[i] + t * ab[i];
        return 2;
    }
    double d5 = -dot3(ab, c), d6 = -dot3(ac, c);
    if (d6 >= 0 && d5 <= d6) { copy3(c, W[0]); copy3(c, v); return 1; }
    double vb = d5*d2 - d1*d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0) {
        double t = d2 / (d2 - d6);
        for (int i = 0; i < 3; i++) v[i] = a[i] + t * ac[i];
        copy3(c, W[1]);
        return 2;
    }
    double va = d3*d6 - d5*d4;
    if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0 && (d4 - d3) + (d5 - d6) > 0) {
        double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        for (int i = 0; i < 3; i++) v[i] = b[i] + t * (c[i] - b[i]);
        copy3(b, W[0]); copy3(c, W[1]);
        return 2;
    }
    double den = va + vb + vc;
    if (!(den > 0)) {                  /* degenerate: the best of its edges */
        double best = INFINITY, bv[3] = {0, 0, 0}, E[2][3] = {{0, 0, 0}, {0, 0, 0}};
        int bn = 0;
        int e[3][2] = {{0, 1}, {0, 2}, {1, 2}};
        for (int k = 0; k < 3; k++) {
            double T[4][3], x[3];
            copy3(W[e[k][0]], T[0]); copy3(W[e[k][1]], T[1]);
            int n = closest_segment(T, x);
            double dd = dot3(x, x);
            if (dd < best) { best = dd; copy3(x, bv); bn = n; copy3(T[0], E[0]); copy3(T[1], E[1]); }
        }
        copy3(E[0], W[0]); copy3(E[1], W[1]); copy3(bv, v);
        return bn;
    }
    double s = vb / den, t = vc / den;
    for (int i = 0; i < 3; i++) v[i] = a[i] + s * ab[i] + t * ac[i];
    return 3;
}

/* Closest point to the origin on tetrahedron W; 4 when the origin is inside (then *depth is its
 * distance to the nearest face: the shapes overlap by at least that much). */
static int closest_tetra(double W[4][3], double *v, double *depth) {
    static const int F[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
    double best = INFINITY, bv[3] = {0, 0, 0}, BW[4][3];
    int bn = -1, inside = 1;
    double dmin = INFINITY;
    for (int f = 0; f < 4; f++) {
        const double *a = W[F[f][0]], *b = W[F[f][1]], *c = W[F[f][2]], *d = W[F[f][3]];
        double ab[3], ac[3], n[3], ad[3];
        sub3(b, a, ab); sub3(c, a, ac); cross3(ab, ac, n);
        sub3(d, a, ad);
        double sp = -dot3(a, n), sd = dot3(ad, n);
        double nn = sqrt(dot3(n, n));
        int outside;
        if (!(fabs(sd) > 1e-14 * nn * (sqrt(dot3(ad, ad)) + 1e-300))) outside = 1;   /* flat */
        else outside = sp * sd < 0;
        if (!outside) {
            if (nn > 0) { double h = fabs(sp) / nn; if (h < dmin) dmin = h; }
            else dmin = 0;
            continue;
        }
        inside = 0;
        double T[4][3], x[3];
        copy3(a, T[0]); copy3(b, T[1]); copy3(c, T[2]);
        int k = closest_triangle(T, x);
        double dd = dot3(x, x);
        if (dd < best) { best = dd; copy3(x, bv); bn = k; memcpy(BW, T, sizeof T); }
    }
    if (inside) { *depth = dmin; return 4; }
    memcpy(W, BW, sizeof BW);
    copy3(bv, v);
    return bn;
}

/* Does direction n separate A from B by more than hi (A on its + side)? */
static int separated(const Shape *A, const Shape *B, const double *n, double hi) {
    double a[3], b[3], nn[3] = {-n[0], -n[1], -n[2]};
    support(A, nn, a); support(B, n, b);
    double gap = dot3(n, a) - dot3(n, b);
    return gap > 0 && gap * gap > hi * hi * dot3(n, n) && hi >= 0;
}

/* 1: farther apart than hi; 0: closer than lo (or overlapping by more than -lo); -1: undecided.
 * axis (3 numbers, or NULL) receives a direction that separates them by more than hi on 1, else 0. */
static int gjk(const Shape *A, const Shape *B, double lo, double hi, const double *guess, double *axis) {
    double W[4][3], v[3], a[3], b[3], d[3];
    double lb = 0.0;                   /* best lower bound on the distance */
    double best[3] = {0, 0, 0};        /* the direction of that bound */
    if (axis) axis[0] = axis[1] = axis[2] = 0;
    int n = 0;
    d[0] = guess[0]; d[1] = guess[1]; d[2] = guess[2];
    if (dot3(d, d) == 0) d[0] = 1;
    {
        double nd[3] = {-d[0], -d[1], -d[2]};
        support(A, d, a); support(B, nd, b);
        sub3(a, b, v);
    }
    double hi2 = hi > 0 ? hi * hi : 0.0;
    double prev = INFINITY;
    for (int it = 0; it < MAX_ITER; it++) {
        double vv = dot3(v, v);
        if (vv <= 1e-30) return lo >= 0 ? 0 : -1;          /* touching: distance 0 */
        double nv[3] = {-v[0], -v[1], -v[2]};
        support(A, nv, a); support(B, v, b);
        double w[3]; sub3(a, b, w);
        double vw = dot3(v, w);
        if (vw > 0) {
            if (vw * vw > vv * hi2 && hi >= 0) {              /* a separating plane farther than hi */
                if (axis) copy3(v, axis);
                return 1;
            }
            double l = vw / sqrt(vv);
            if (l > lb) { lb = l; copy3(v, best); }
        }
        if (vv - vw <= 1e-12 * vv) break;                     /* converged: distance ~ |v| */
        for (int k = 0; k < n; k++)
            if (W[k][0] == w[0] && W[k][1] == w[1] && W[k][2] == w[2]) goto done;
        copy3(w, W[n]); n++;
        double depth = 0;
        switch (n) {
        case 2: n = closest_segment(W, v); break;
        case 3: n = closest_triangle(W, v); break;
        case 4: n = closest_tetra(W, v, &depth); break;
        default: n = 1; copy3(w, v);
        }
        if (n == 4) return -depth <= lo ? 0 : -1;
        vv = dot3(v, v);
        if (sqrt(vv) <= lo) return 0;
        if (!(vv < prev * (1 - 1e-14))) break;                /* no progress */
        prev = vv;
    }
done:
    {
        double dist = sqrt(dot3(v, v));
        if (lb > hi) {
            if (axis) copy3(best, axis);
            return 1;
        }
        if (dist <= lo) return 0;
        return -1;
    }
}

/* ------------------------------------------------------------------ bounding volumes */

static inline double min3(double a, double b, double c) { double m = a < b ? a : b; return m < c ? m : c; }
static inline double max3(double a, double b, double c) { double m = a > b ? a : b; return m > c ? m : c; }

static void tri_box(const double *t, double *lo, double *hi) {
    for (int i = 0; i < 3; i++) {
        lo[i] = min3(t[i], t[3 + i], t[6 + i]);
        hi[i] = max3(t[i], t[3 + i], t[6 + i]);
    }
}

/* Does piece p's world box, grown by m, meet the box (lo, hi)? */
static inline int piece_box(const Piece *p, double m, const double *lo, const double *hi) {
    for (int i = 0; i < 3; i++) {
        double e = p->wh[i] + m;
        if (p->wc[i] + e < lo[i] || p->wc[i] - e > hi[i]) return 0;
    }
    return 1;
}

static int build_node(Checker *c, int first, int count, int *next) {
    int id = (*next)++;
    Node *nd = &c->nodes[id];
    for (int i = 0; i < 3; i++) { nd->lo[i] = INFINITY; nd->hi[i] = -INFINITY; }
    for (int k = first; k < first + count; k++) {
        double lo[3], hi[3];
        tri_box(c->tris + 9 * c->order[k], lo, hi);
        for (int i = 0; i < 3; i++) { nd->lo[i] = fmin(nd->lo[i], lo[i]); nd->hi[i] = fmax(nd->hi[i], hi[i]); }
    }
    nd->first = first; nd->count = count; nd->left = nd->right = -1;
    if (count <= 4) return id;
    int ax = 0;
    double ext = -1;
    for (int i = 0; i < 3; i++) if (nd->hi[i] - nd->lo[i] > ext) { ext = nd->hi[i] - nd->lo[i]; ax = i; }
    /* partial sort by centroid on the widest axis (insertion into halves around the median) */
    int *o = c->order + first;
    double mid = 0.5 * (nd->lo[ax] + nd->hi[ax]);
    int i = 0, j = count - 1;
    while (i <= j) {
        const double *t = c->tris + 9 * o[i];
        double cen = (t[ax] + t[3 + ax] + t[6 + ax]) / 3.0;
        if (cen < mid) i++;
        else { int s = o[i]; o[i] = o[j]; o[j] = s; j--; }
    }
    if (i == 0 || i == count) i = count / 2;                  /* all on one side: split the list */
    int l = build_node(c, first, i, next);
    int r = build_node(c, first + i, count - i, next);
    nd = &c->nodes[id];
    nd->left = l; nd->right = r;
    return id;
}

static inline int sphere_box(const double *c, double r, const double *lo, const double *hi) {
    double d = 0;
    for (int i = 0; i < 3; i++) {
        double e = c[i] < lo[i] ? lo[i] - c[i] : c[i] > hi[i] ? c[i] - hi[i] : 0;
        d += e * e;
    }
    return d <= r * r;
}

/* Oriented boxes: a piece's vertex box in its link frame (centre wc, half extents h, axes the
 * columns of its link's rotation).  A box holds its piece, so a box farther than m from a shape
 * leaves the piece farther than m too. */

/* Is the piece's box farther than m from the other piece's box (15 separating axes)? */
static int boxes_apart(const Piece *p, const Piece *q, double m) {
    const double *A = p->tf->R, *B = q->tf->R;    /* axis i of a box: column i (R[3 k + i]) */
    double C[3][3], AC[3][3], T[3], t[3];
    sub3(q->wc, p->wc, t);
    for (int i = 0; i < 3; i++) {
        T[i] = A[i] * t[0] + A[3 + i] * t[1] + A[6 + i] * t[2];
        for (int j = 0; j < 3; j++) {
            C[i][j] = A[i] * B[j] + A[3 + i] * B[3 + j] + A[6 + i] * B[6 + j];
            AC[i][j] = fabs(C[i][j]) + 1e-9;       /* a margin for near-parallel edge axes */
        }
    }
    const double *a = p->h, *b = q->h;
    for (int i = 0; i < 3; i++)
        if (fabs(T[i]) > a[i] + b[0] * AC[i][0] + b[1] * AC[i][1] + b[2] * AC[i][2] + m) return 1;
    for (int j = 0; j < 3; j++) {
        double tj = T[0] * C[0][j] + T[1] * C[1][j] + T[2] * C[2][j];
        if (fabs(tj) > a[0] * AC[0][j] + a[1] * AC[1][j] + a[2] * AC[2][j] + b[j] + m) return 1;
    }
    for (int i = 0; i < 3; i++) {
        int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; j++) {
            int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            double ra = a[i1] * AC[i2][j] + a[i2] * AC[i1][j];
            double rb = b[j1] * AC[i][j2] + b[j2] * AC[i][j1];
            double tl = fabs(T[i2] * C[i1][j] - T[i1] * C[i2][j]);
            /* the axis A_i x B_j has length sin(angle) <= 1: a margin m on it is at most m */
            if (tl > ra + rb + m) return 1;
        }
    }
    return 0;
}

/* Is the piece's box farther than m from triangle tri (13 separating axes)? */
static int box_triangle_apart(const Piece *p, const double *tri, double m) {
    const double *R = p->tf->R;
    double v[3][3], e[3][3];
    for (int k = 0; k < 3; k++) {               /* the triangle in the box's frame */
        double d[3]; sub3(tri + 3 * k, p->wc, d);
        for (int i = 0; i < 3; i++) v[k][i] = R[i] * d[0] + R[3 + i] * d[1] + R[6 + i] * d[2];
    }
    sub3(v[1], v[0], e[0]); sub3(v[2], v[1], e[1]); sub3(v[0], v[2], e[2]);
    const double *h = p->h;
    for (int i = 0; i < 3; i++) {                /* the box's faces */
        double lo = min3(v[0][i], v[1][i], v[2][i]), hi = max3(v[0][i], v[1][i], v[2][i]);
        if (lo > h[i] + m || hi < -h[i] - m) return 1;
    }
    double n[3]; cross3(e[0], e[1], n);         /* the triangle's plane */
    {
        double r = h[0] * fabs(n[0]) + h[1] * fabs(n[1]) + h[2] * fabs(n[2]);
        double dd = dot3(n, v[0]), len = sqrt(dot3(n, n));
        if (len > 0 && fabs(dd) > r + m * len) return 1;
    }
    for (int i = 0; i < 3; i++)                  /* box axis x triangle edge */
        for (int k = 0; k < 3; k++) {
            double L[3] = {0, 0, 0};
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
            L[i1] = -e[k][i2]; L[i2] = e[k][i1];   /* unit axis i x e_k */
            double len = sqrt(L[i1] * L[i1] + L[i2] * L[i2]);
            if (!(len > 1e-12)) continue;
            double p0 = dot3(L, v[0]), p1 = dot3(L, v[1]), p2 = dot3(L, v[2]);
            double r = h[i1] * fabs(L[i1]) + h[i2] * fabs(L[i2]);
            if (min3(p0, p1, p2) > r + m * len || max3(p0, p1, p2) < -r - m * len) return 1;
        }
    return 0;
}

/* ------------------------------------------------------------------ the verdict */

static int piece_triangle(Checker *c, Piece *p, int t, double lo, double hi) {
    Shape A = {p, NULL}, B = {NULL, c->tris + 9 * t};
    const double *tri = B.tri, *tn = c->normals + 3 * t;
    if (hi >= 0 && box_triangle_apart(p, tri, hi)) return 1;
    /* the triangle's own plane first: it separates a piece lying on one side of it */
    double side[3], off[3];
    sub3(p->wc, tri, off);
    double s = dot3(tn, off) < 0 ? -1.0 : 1.0;
    side[0] = s * tn[0]; side[1] = s * tn[1]; side[2] = s * tn[2];
    if (dot3(side, side) > 0 && separated(&A, &B, side, hi)) return 1;
    double g[3] = {(tri[0] + tri[3] + tri[6]) / 3 - p->wc[0], (tri[1] + tri[4] + tri[7]) / 3 - p->wc[1],
                   (tri[2] + tri[5] + tri[8]) / 3 - p->wc[2]};
    c->n_gjk++;
    return gjk(&A, &B, lo, hi, g, NULL);
}

static int piece_pair(Checker *c, int k, double lo, double hi) {
    Piece *p = &c->pieces[c->pairs[2*k]], *q = &c->pieces[c->pairs[2*k + 1]];
    double g[3]; sub3(q->wc, p->wc, g);
    double reach = p->r + q->r + hi;
    if (dot3(g, g) > reach * reach) return 1;
    if (hi >= 0 && boxes_apart(p, q, hi)) return 1;
    Shape A = {p, NULL}, B = {q, NULL};
    /* the direction that separated them at the last row first: neighbouring rows share it */
    double *axis = c->axes + 3 * k;
    if (dot3(axis, axis) > 0 && separated(&A, &B, axis, hi)) return 1;
    c->n_gjk++;
    return gjk(&A, &B, lo, hi, g, axis);
}

/* The triangles near piece p: 1, 0 or -1 as for the whole verdict. */
static int piece_obstacles(Checker *c, int pi, double lo, double hi) {
    if (!c->nnodes) return 1;
    Piece *p = &c->pieces[pi];
    double reach = p->r + hi;
    int top = 0, out = 1;
    c->stack[top++] = 0;
    while (top) {
        Node *nd = &c->nodes[c->stack[--top]];
        if (!piece_box(p, hi, nd->lo, nd->hi) || !sphere_box(p->wc, reach, nd->lo, nd->hi)) continue;
        if (nd->left < 0) {
            for (int k = nd->first; k < nd->first + nd->count; k++) {
                const double *box = c->tbox + 6 * k;
                if (!piece_box(p, hi, box, box + 3) || !sphere_box(p->wc, reach, box, box + 3)) continue;
                int t = c->order[k];
                int r = piece_triangle(c, p, t, lo, hi);
                if (r == 0) { c->hit_kind = 1; c->hit_a = pi; c->hit_b = t; return 0; }
                if (r < 0) out = -1;
            }
        } else {
            c->stack[top++] = nd->left;
            c->stack[top++] = nd->right;
        }
    }
    return out;
}

static int get_buffer(PyObject *obj, Py_buffer *view, Py_ssize_t itemsize, const char *what);

/* The robots at a Conf row of n numbers: forward kinematics, the pieces' world spheres. */
static int place_values(Checker *c, const double *vals, Py_ssize_t n) {
    for (int r = 0; r < c->nrobots; r++) {
        Robot *rb = &c->robots[r];
        int s = rb->start, need = s + 7 * rb->se3 + rb->nq;
        if (need > n) {
            PyErr_Format(PyExc_ValueError, "a Conf row of %d numbers is too short for this layout", (int)n);
            return -1;
        }
        if (rb->se3) tf_pose(vals + s, &rb->world[0]);
        else rb->world[0] = rb->home;
        const double *q = vals + s + 7 * rb->se3 - 1;
        for (int k = 1; k < rb->nlinks; k++) {
            Tf o, m;
            tf_from12(rb->origin + 12 * k, &o);
            tf_mul(&rb->world[rb->parent[k]], &o, &m);
            if (rb->kind[k] == 0 || rb->kind[k] == 3 || q[k] == 0.0) rb->world[k] = m;
            else {
                Tf j;
                tf_joint(rb->kind[k], rb->axis + 3 * k, q[k], &j);
                tf_mul(&m, &j, &rb->world[k]);
            }
        }
    }
    for (int i = 0; i < c->npieces; i++) {
        Piece *p = &c->pieces[i];
        p->tf = &c->robots[p->robot].world[p->link];
        tf_point(p->tf, p->c, p->wc);
        const double *R = p->tf->R;
        for (int k = 0; k < 3; k++)
            p->wh[k] = fabs(R[3*k]) * p->h[0] + fabs(R[3*k + 1]) * p->h[1] + fabs(R[3*k + 2]) * p->h[2];
    }
    return 0;
}

static int place(Checker *c, PyObject *row) {
    PyObject *seq = PySequence_Fast(row, "a Conf row must be a sequence of numbers");
    if (!seq) return -1;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(seq);
    PyObject **items = PySequence_Fast_ITEMS(seq);
    double buf[64], *vals = buf;
    if (n > 64 && !(vals = (double *)malloc(n * sizeof(double)))) { Py_DECREF(seq); PyErr_NoMemory(); return -1; }
    int out = 0;
    for (Py_ssize_t i = 0; i < n && !out; i++) {
        vals[i] = PyFloat_AsDouble(items[i]);
        if (vals[i] == -1.0 && PyErr_Occurred()) out = -1;
    }
    Py_DECREF(seq);
    if (!out) out = place_values(c, vals, n);
    if (vals != buf) free(vals);
    return out;
}

/* 1, 0 or -1 for the row the robots were placed at. */
static int decide(Checker *c) {
    c->n_calls++;
    double lo = c->touch - c->eps, hi = c->touch + c->eps;
    int out = 1;
    /* the last colliding pair first: planners extend into the same obstacle many times in a row */
    if (c->hit_kind == 1 && c->hit_a < c->npieces && c->hit_b < c->ntris) {
        Piece *p = &c->pieces[c->hit_a];
        double blo[3], bhi[3];
        tri_box(c->tris + 9 * c->hit_b, blo, bhi);
        if (sphere_box(p->wc, p->r + hi, blo, bhi) && piece_triangle(c, p, c->hit_b, lo, hi) == 0)
            return 0;
    } else if (c->hit_kind == 2 && c->hit_a < c->npairs) {
        if (piece_pair(c, c->hit_a, lo, hi) == 0) return 0;
    }
    for (int k = 0; k < c->npairs; k++) {
        int r = piece_pair(c, k, lo, hi);
        if (r == 0) { c->hit_kind = 2; c->hit_a = k; return 0; }
        if (r < 0) out = -1;
    }
    for (int i = 0; i < c->npieces; i++) {
        int r = piece_obstacles(c, i, lo, hi);
        if (r == 0) return 0;
        if (r < 0) out = -1;
    }
    if (out < 0) c->n_undecided++;
    return out;
}

static PyObject *Checker_verdict(Checker *c, PyObject *row) {
    if (place(c, row) < 0) return NULL;
    return PyLong_FromLong(decide(c));
}

/* verdicts(rows float64[m x d], d, first_only) -> bytes of m codes (0 colliding, 1 free, 2 undecided);
 * with first_only the codes stop after the first colliding row. */
static PyObject *Checker_verdicts(Checker *c, PyObject *args) {
    PyObject *obj;
    int d, first_only;
    if (!PyArg_ParseTuple(args, "Oip", &obj, &d, &first_only)) return NULL;
    Py_buffer b;
    if (get_buffer(obj, &b, 8, "rows") < 0) return NULL;
    Py_ssize_t m = d > 0 ? b.len / (8 * (Py_ssize_t)d) : 0;
    if (d <= 0 || b.len != 8 * (Py_ssize_t)d * m) {
        PyBuffer_Release(&b);
        PyErr_SetString(PyExc_ValueError, "verdicts: the buffer is not m rows of d numbers");
        return NULL;
    }
    char *codes = (char *)malloc(m ? m : 1);
    if (!codes) { PyBuffer_Release(&b); return PyErr_NoMemory(); }
    Py_ssize_t k = 0;
    const double *rows = (const double *)b.buf;
    for (; k < m; k++) {
        if (place_values(c, rows + k * d, d) < 0) { free(codes); PyBuffer_Release(&b); return NULL; }
        int v = decide(c);
        codes[k] = (char)(v < 0 ? 2 : v);
        if (first_only && v == 0) { k++; break; }
    }
    PyBuffer_Release(&b);
    PyObject *res = PyBytes_FromStringAndSize(codes, k);
    free(codes);
    return res;
}

/* A row given as a sequence of d numbers into out[d]; -1 with an exception otherwise. */
static int read_row(PyObject *row, double *out, Py_ssize_t d, const char *what) {
    PyObject *seq = PySequence_Fast(row, "a Conf row must be a sequence of numbers");
    if (!seq) return -1;
    if (PySequence_Fast_GET_SIZE(seq) != d) {
        Py_DECREF(seq);
        PyErr_Format(PyExc_ValueError, "between: %s has %zd numbers, the bounds %zd", what,
                     PySequence_Fast_GET_SIZE(seq), d);
        return -1;
    }
    PyObject **items = PySequence_Fast_ITEMS(seq);
    for (Py_ssize_t i = 0; i < d; i++) {
        out[i] = PyFloat_AsDouble(items[i]);
        if (out[i] == -1.0 && PyErr_Occurred()) { Py_DECREF(seq); return -1; }
    }
    Py_DECREF(seq);
    return 0;
}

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

/* row_between(a, b, t, quats int32[4 q], qeps) -> the edge's row at t as a list (see between). */
static PyObject *Checker_row_between(Checker *c, PyObject *args) {
    PyObject *oa, *ob, *oq;
    double t, qeps;
    if (!PyArg_ParseTuple(args, "OOdOd", &oa, &ob, &t, &oq, &qeps)) return NULL;
    Py_ssize_t d = PyObject_Length(oa);
    if (d < 0) return NULL;
    if (d > 1024) { PyErr_SetString(PyExc_ValueError, "row_between: rows of more than 1024 numbers"); return NULL; }
    double a[1024], b[1024], row[1024], Q[64][11];
    if (read_row(oa, a, d, "a") < 0 || read_row(ob, b, d, "b") < 0) return NULL;
    Py_buffer qb;
    if (get_buffer(oq, &qb, 16, "quats") < 0) return NULL;
    Py_ssize_t nq = qb.len / 16;
    const int *quats = (const int *)qb.buf;
    for (Py_ssize_t j = 0; j < 4 * nq; j++)
        if (quats[j] < 0 || quats[j] >= d) nq = -1;
    if (nq < 0 || nq > 64) {
        PyBuffer_Release(&qb);
        PyErr_SetString(PyExc_ValueError, "row_between: bad quaternion columns");
        return NULL;
    }
    slerp_setup(a, b, quats, nq, qeps, Q);
    edge_row(a, b, d, t, quats, nq, Q, row);
    PyBuffer_Release(&qb);
    PyObject *out = PyList_New(d);
    if (!out) return NULL;
    for (Py_ssize_t j = 0; j < d; j++) PyList_SET_ITEM(out, j, PyFloat_FromDouble(row[j]));
    return out;
}

/* between(a, b, ts float64[m], cols int32[k], lo float64[k], hi float64[k], quats int32[4 q], qeps)
 * -> bytes of codes for the rows of the edge a -> b at the fractions ts, in that order, as the motion
 * checker interpolates them (space.Layout.interp_array, bit for bit): a + (b - a) t, and each
 * quaternion (4 columns of quats) slerped, the shorter way, within qeps of parallel: a's.  Codes:
 * 3 out of bounds (a column of cols past [lo, hi] by more than DBL_EPSILON, or not finite; a
 * quaternion's norm off 1 by qeps or more), else 0 colliding, 1 free, 2 undecided; they stop after
 * the first 0 or 3. */
static PyObject *Checker_between(Checker *c, PyObject *args) {
    PyObject *oa, *ob, *ot, *oc, *ol, *oh, *oq;
    double qeps;
    if (!PyArg_ParseTuple(args, "OOOOOOOd", &oa, &ob, &ot, &oc, &ol, &oh, &oq, &qeps)) return NULL;
    Py_ssize_t d = PyObject_Length(oa);
    if (d < 0) return NULL;
    if (d > 1024) { PyErr_SetString(PyExc_ValueError, "between: rows of more than 1024 numbers"); return NULL; }
    double a[1024], b[1024], row[1024];
    if (read_row(oa, a, d, "a") < 0 || read_row(ob, b, d, "b") < 0) return NULL;
    Py_buffer t, k, lo, hi;
    if (get_buffer(ot, &t, 8, "ts") < 0) return NULL;
    if (get_buffer(oc, &k, 4, "cols") < 0) { PyBuffer_Release(&t); return NULL; }
    if (get_buffer(ol, &lo, 8, "lo") < 0) { PyBuffer_Release(&t); PyBuffer_Release(&k); return NULL; }
    if (get_buffer(oh, &hi, 8, "hi") < 0) {
        PyBuffer_Release(&t); PyBuffer_Release(&k); PyBuffer_Release(&lo); return NULL;
    }
    Py_buffer qb;
    if (get_buffer(oq, &qb, 16, "quats") < 0) {
        PyBuffer_Release(&t); PyBuffer_Release(&k); PyBuffer_Release(&lo); PyBuffer_Release(&hi); return NULL;
    }
    PyObject *res = NULL;
    Py_ssize_t m = t.len / 8, nk = k.len / 4, nq = qb.len / 16;
    const double *ts = (const double *)t.buf, *L = (const double *)lo.buf, *H = (const double *)hi.buf;
    const int *cols = (const int *)k.buf, *quats = (const int *)qb.buf;
    char *codes = NULL;
    double Q[64][11];                 /* per quaternion: q1[4], q2[4], theta, d, sign of s1 */
    if (lo.len != 8 * nk || hi.len != 8 * nk) {
        PyErr_SetString(PyExc_ValueError, "between: cols, lo and hi differ in length");
        goto out;
    }
    if (nq > 64) { PyErr_SetString(PyExc_ValueError, "between: more than 64 quaternions"); goto out; }
    for (Py_ssize_t j = 0; j < nk; j++)
        if (cols[j] < 0 || cols[j] >= d) { PyErr_SetString(PyExc_ValueError, "between: a column past the row"); goto out; }
    for (Py_ssize_t j = 0; j < 4 * nq; j++)
        if (quats[j] < 0 || quats[j] >= d) { PyErr_SetString(PyExc_ValueError, "between: a column past the row"); goto out; }
    slerp_setup(a, b, quats, nq, qeps, Q);
    codes = (char *)malloc(m ? m : 1);
    if (!codes) { PyErr_NoMemory(); goto out; }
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
        if (place_values(c, row, d) < 0) goto out;
        int v = decide(c);
        codes[n] = (char)(v < 0 ? 2 : v);
        if (v == 0) { n++; break; }
    }
    res = PyBytes_FromStringAndSize(codes, n);
out:
    free(codes);
    PyBuffer_Release(&t); PyBuffer_Release(&k); PyBuffer_Release(&lo); PyBuffer_Release(&hi); PyBuffer_Release(&qb);
    return res;
}

/* ------------------------------------------------------------------ construction */

static int get_buffer(PyObject *obj, Py_buffer *view, Py_ssize_t itemsize, const char *what) {
    if (PyObject_GetBuffer(obj, view, PyBUF_C_CONTIGUOUS) < 0) return -1;
    if (view->len % itemsize) {
        PyBuffer_Release(view);
        PyErr_Format(PyExc_ValueError, "%s: %zd bytes is not a whole number of %zd-byte items", what,
                     view->len, itemsize);
        return -1;
    }
    return 0;
}

static void *copy_buffer(Py_buffer *view) {
    void *p = malloc(view->len ? view->len : 1);
    if (p) memcpy(p, view->buf, view->len);
    return p;
}

/* add_robot(home, parents, kinds, origins, axes): float64 home[12], int32 parents[n], int32 kinds[n],
 * float64 origins[12 n], float64 axes[3 n]; returns the robot's index.  Links of kind 3 (last) are
 * held obstacles: fixed to their parent, with no value in a Conf row. */
static PyObject *Checker_add_robot(Checker *c, PyObject *args) {
    PyObject *oh, *op, *ok, *oo, *oa;
    if (!PyArg_ParseTuple(args, "OOOOO", &oh, &op, &ok, &oo, &oa)) return NULL;
    Py_buffer h, p, k, o, a;
    if (get_buffer(oh, &h, 8, "home") < 0) return NULL;
    if (get_buffer(op, &p, 4, "parents") < 0) { PyBuffer_Release(&h); return NULL; }
    if (get_buffer(ok, &k, 4, "kinds") < 0) { PyBuffer_Release(&h); PyBuffer_Release(&p); return NULL; }
    if (get_buffer(oo, &o, 8, "origins") < 0) { PyBuffer_Release(&h); PyBuffer_Release(&p); PyBuffer_Release(&k); return NULL; }
    if (get_buffer(oa, &a, 8, "axes") < 0) {
        PyBuffer_Release(&h); PyBuffer_Release(&p); PyBuffer_Release(&k); PyBuffer_Release(&o); return NULL;
    }
    int n = (int)(p.len / 4);
    PyObject *res = NULL;
    if (h.len != 12 * 8 || k.len != 4 * n || o.len != 12 * 8 * n || a.len != 3 * 8 * n || n < 1) {
        PyErr_SetString(PyExc_ValueError, "add_robot: inconsistent array sizes");
        goto out;
    }
    const int *par = (const int *)p.buf, *kd = (const int *)k.buf;
    int nq = 0;
    for (int i = 1; i < n; i++) {
        if (par[i] < 0 || par[i] >= i) { PyErr_SetString(PyExc_ValueError, "add_robot: a parent must come first"); goto out; }
        if (kd[i] < 0 || kd[i] > 3 || (kd[i] != 3 && nq != i - 1)) {
            PyErr_SetString(PyExc_ValueError, "add_robot: link kinds 0-2, then the held links (3)");
            goto out;
        }
        if (kd[i] != 3) nq++;
    }
    Robot *rs = realloc(c->robots, (c->nrobots + 1) * sizeof(Robot));
    if (!rs) { PyErr_NoMemory(); goto out; }
    c->robots = rs;
    Robot *rb = &rs[c->nrobots];
    memset(rb, 0, sizeof *rb);
    rb->nlinks = n;
    rb->nq = nq;
    rb->parent = copy_buffer(&p); rb->kind = copy_buffer(&k);
    rb->origin = copy_buffer(&o); rb->axis = copy_buffer(&a);
    rb->world = calloc(n, sizeof(Tf));
    tf_from12((const double *)h.buf, &rb->home);
    res = PyLong_FromLong(c->nrobots++);
out:
    PyBuffer_Release(&h); PyBuffer_Release(&p); PyBuffer_Release(&k); PyBuffer_Release(&o); PyBuffer_Release(&a);
    return res;
}

/* add_piece(robot, link, vertices float64[3 m], adj_start int32[m + 1], adj int32[e]) -> index */
static PyObject *Checker_add_piece(Checker *c, PyObject *args) {
    int robot, link;
    PyObject *ov, *os, *oj;
    if (!PyArg_ParseTuple(args, "iiOOO", &robot, &link, &ov, &os, &oj)) return NULL;
    if (robot < 0 || robot >= c->nrobots || link < 0 || link >= c->robots[robot].nlinks) {
        PyErr_SetString(PyExc_ValueError, "add_piece: no such robot link");
        return NULL;
    }
    Py_buffer v, s, j;
    if (get_buffer(ov, &v, 8, "vertices") < 0) return NULL;
    if (get_buffer(os, &s, 4, "adj_start") < 0) { PyBuffer_Release(&v); return NULL; }
    if (get_buffer(oj, &j, 4, "adj") < 0) { PyBuffer_Release(&v); PyBuffer_Release(&s); return NULL; }
    int m = (int)(v.len / 24);
    PyObject *res = NULL;
    const int *st = (const int *)s.buf;
    if (m < 1 || v.len != 24 * m || s.len != 4 * (m + 1) || st[0] != 0 || st[m] * 4 != j.len) {
        PyErr_SetString(PyExc_ValueError, "add_piece: inconsistent array sizes");
        goto out;
    }
    for (int i = 0; i < (int)(j.len / 4); i++) {
        int x = ((const int *)j.buf)[i];
        if (x < 0 || x >= m) { PyErr_SetString(PyExc_ValueError, "add_piece: bad neighbour index"); goto out; }
    }
    Piece *ps = realloc(c->pieces, (c->npieces + 1) * sizeof(Piece));
    if (!ps) { PyErr_NoMemory(); goto out; }
    c->pieces = ps;
    Piece *p = &ps[c->npieces];
    memset(p, 0, sizeof *p);
    p->robot = robot; p->link = link; p->nv = m;
    p->v = copy_buffer(&v);
    p->adj_start = copy_buffer(&s);
    p->adj = j.len ? copy_buffer(&j) : NULL;
    /* bounding sphere: centre of the vertices' box, radius to the farthest vertex */
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < m; i++)
        for (int k = 0; k < 3; k++) { lo[k] = fmin(lo[k], p->v[3*i + k]); hi[k] = fmax(hi[k], p->v[3*i + k]); }
    for (int k = 0; k < 3; k++) {
        p->c[k] = 0.5 * (lo[k] + hi[k]);
        p->h[k] = 0.5 * (hi[k] - lo[k]) * (1 + 1e-12) + 1e-12;
    }
    double r2 = 0;
    for (int i = 0; i < m; i++) { double d[3]; sub3(p->v + 3*i, p->c, d); r2 = fmax(r2, dot3(d, d)); }
    p->r = sqrt(r2) * (1 + 1e-12) + 1e-12;
    res = PyLong_FromLong(c->npieces++);
out:
    PyBuffer_Release(&v); PyBuffer_Release(&s); PyBuffer_Release(&j);
    return res;
}

/* set_pairs(int32[2 k]): the piece pairs to test (robot-robot and self pairs). */
static PyObject *Checker_set_pairs(Checker *c, PyObject *arg) {
    Py_buffer b;
    if (get_buffer(arg, &b, 8, "pairs") < 0) return NULL;
    int k = (int)(b.len / 8);
    const int *x = (const int *)b.buf;
    for (int i = 0; i < 2 * k; i++)
        if (x[i] < 0 || x[i] >= c->npieces) {
            PyBuffer_Release(&b);
            PyErr_SetString(PyExc_ValueError, "set_pairs: no such piece");
            return NULL;
        }
    free(c->pairs); free(c->axes);
    c->pairs = copy_buffer(&b);
    c->axes = calloc(3 * (size_t)k + 1, sizeof(double));
    c->npairs = 0;
    PyBuffer_Release(&b);
    if (!c->pairs || !c->axes) return PyErr_NoMemory();
    c->npairs = k;
    c->hit_kind = 0;
    Py_RETURN_NONE;
}

/* set_triangles(float64[9 t]): the static obstacles' triangles, world frame. */
static PyObject *Checker_set_triangles(Checker *c, PyObject *arg) {
    Py_buffer b;
    if (get_buffer(arg, &b, 72, "triangles") < 0) return NULL;
    int t = (int)(b.len / 72);
    free(c->tris); free(c->order); free(c->nodes); free(c->stack); free(c->tbox); free(c->normals);
    c->tris = copy_buffer(&b);
    PyBuffer_Release(&b);
    c->ntris = c->nnodes = 0;
    c->order = malloc((t ? t : 1) * sizeof(int));
    c->nodes = malloc((2 * t + 1) * sizeof(Node));
    c->stack = malloc((2 * t + 2) * sizeof(int));
    c->tbox = malloc((6 * t + 1) * sizeof(double));
    c->normals = malloc((3 * t + 1) * sizeof(double));
    if (!c->tris || !c->order || !c->nodes || !c->stack || !c->tbox || !c->normals) return PyErr_NoMemory();
    for (int i = 0; i < t; i++) {
        const double *x = c->tris + 9 * i;
        for (int k = 0; k < 9; k++)
            if (!isfinite(x[k])) { PyErr_SetString(PyExc_ValueError, "set_triangles: a coordinate is not finite"); return NULL; }
        c->order[i] = i;
        double e1[3], e2[3], *n = c->normals + 3 * i;
        sub3(x + 3, x, e1); sub3(x + 6, x, e2); cross3(e1, e2, n);
        double len = sqrt(dot3(n, n));
        if (len > 1e-300) { n[0] /= len; n[1] /= len; n[2] /= len; }
        else n[0] = n[1] = n[2] = 0;
    }
    int next = 0;
    if (t) build_node(c, 0, t, &next);
    for (int k = 0; k < t; k++) tri_box(c->tris + 9 * c->order[k], c->tbox + 6 * k, c->tbox + 6 * k + 3);
    c->ntris = t;
    c->nnodes = next;
    c->hit_kind = 0;
    Py_RETURN_NONE;
}

/* set_layout(robot, se3, start): where the robot's numbers start in a Conf row, and whether its
 * base pose is among them (else it stays at its home). */
static PyObject *Checker_set_layout(Checker *c, PyObject *args) {
    int r, se3, start;
    if (!PyArg_ParseTuple(args, "iii", &r, &se3, &start)) return NULL;
    if (r < 0 || r >= c->nrobots || start < 0) { PyErr_SetString(PyExc_ValueError, "set_layout: no such robot"); return NULL; }
    c->robots[r].se3 = se3 != 0;
    c->robots[r].start = start;
    Py_RETURN_NONE;
}

static PyObject *Checker_link_frames(Checker *c, PyObject *args) {
    PyObject *row; int r;
    if (!PyArg_ParseTuple(args, "Oi", &row, &r)) return NULL;
    if (r < 0 || r >= c->nrobots) { PyErr_SetString(PyExc_ValueError, "no such robot"); return NULL; }
    if (place(c, row) < 0) return NULL;
    Robot *rb = &c->robots[r];
    PyObject *out = PyList_New(rb->nlinks);
    for (int k = 0; k < rb->nlinks; k++) {
        PyObject *m = PyList_New(12);
        for (int i = 0; i < 9; i++) PyList_SET_ITEM(m, i, PyFloat_FromDouble(rb->world[k].R[i]));
        for (int i = 0; i < 3; i++) PyList_SET_ITEM(m, 9 + i, PyFloat_FromDouble(rb->world[k].t[i]));
        PyList_SET_ITEM(out, k, m);
    }
    return out;
}

static PyObject *Checker_stats(Checker *c, PyObject *Py_UNUSED(ignored)) {
    return Py_BuildValue("{s:L,s:L,s:L,s:i,s:i,s:i}", "calls", c->n_calls, "gjk", c->n_gjk,
                         "undecided", c->n_undecided, "pieces", c->npieces, "pairs", c->npairs,
                         "triangles", c->ntris);
}

static int Checker_init(Checker *c, PyObject *args, PyObject *kw) {
    static char *names[] = {"touch", "eps", NULL};
    double touch = 0, eps = 1e-5;
    if (!PyArg_ParseTupleAndKeywords(args, kw, "|dd", names, &touch, &eps)) return -1;
    if (!(eps > 0) || !isfinite(touch)) { PyErr_SetString(PyExc_ValueError, "eps must be > 0, touch finite"); return -1; }
    c->touch = touch; c->eps = eps;
    return 0;
}

static void Checker_dealloc(Checker *c) {
    for (int r = 0; r < c->nrobots; r++) {
        Robot *rb = &c->robots[r];
        free(rb->parent); free(rb->kind); free(rb->origin); free(rb->axis); free(rb->world);
    }
    free(c->robots);
    for (int i = 0; i < c->npieces; i++) { free(c->pieces[i].v); free(c->pieces[i].adj_start); free(c->pieces[i].adj); }
    free(c->pieces);
    free(c->pairs); free(c->axes); free(c->tris); free(c->order); free(c->nodes); free(c->stack);
    free(c->tbox); free(c->normals);
    Py_TYPE(c)->tp_free((PyObject *)c);
}

static PyMethodDef Checker_methods[] = {
    {"add_robot", (PyCFunction)Checker_add_robot, METH_VARARGS, "Add a robot's kinematic tree; its index."},
    {"add_piece", (PyCFunction)Checker_add_piece, METH_VARARGS, "Add a convex piece of a robot link; its index."},
    {"set_pairs", (PyCFunction)Checker_set_pairs, METH_O, "Set the piece pairs to test."},
    {"set_triangles", (PyCFunction)Checker_set_triangles, METH_O, "Set the obstacles' triangles (world frame)."},
    {"set_layout", (PyCFunction)Checker_set_layout, METH_VARARGS, "Set where a robot's numbers sit in a Conf row."},
    {"verdict", (PyCFunction)Checker_verdict, METH_O, "1 free, 0 colliding, -1 undecided for a Conf row."},
    {"verdicts", (PyCFunction)Checker_verdicts, METH_VARARGS, "Codes 0 colliding, 1 free, 2 undecided of rows."},
    {"between", (PyCFunction)Checker_between, METH_VARARGS, "Codes of the rows of an edge, bounds first (3: out)."},
    {"row_between", (PyCFunction)Checker_row_between, METH_VARARGS, "The row of an edge at a fraction, as a list."},
    {"link_frames", (PyCFunction)Checker_link_frames, METH_VARARGS, "A robot's link frames at a Conf row."},
    {"stats", (PyCFunction)Checker_stats, METH_NOARGS, "Counters of the calls so far."},
    {NULL, NULL, 0, NULL}
};

static PyTypeObject CheckerType = {
    PyVarObject_HEAD_INIT(NULL, 0)
    .tp_name = "kauthpy.collision._fastcheck.Checker",
    .tp_basicsize = sizeof(Checker),
    .tp_flags = Py_TPFLAGS_DEFAULT,
    .tp_doc = "Collision verdicts of convex robot pieces against triangles and each other.",
    .tp_new = PyType_GenericNew,
    .tp_init = (initproc)Checker_init,
    .tp_dealloc = (destructor)Checker_dealloc,
    .tp_methods = Checker_methods,
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_fastcheck", "Compiled collision verdicts for the planners' hot path.", -1, NULL
};

PyMODINIT_FUNC PyInit__fastcheck(void) {
    if (PyType_Ready(&CheckerType) < 0) return NULL;
    PyObject *m = PyModule_Create(&module);
    if (!m) return NULL;
    Py_INCREF(&CheckerType);
    if (PyModule_AddObject(m, "Checker", (PyObject *)&CheckerType) < 0) {
        Py_DECREF(&CheckerType); Py_DECREF(m); return NULL;
    }
    return m;
}
