/* GJK on convex pieces and triangles: separating directions, distance bounds, overlap depth. */
#include "fastcheck.h"

#define MAX_ITER 96
#define HILL_MIN 48    /* pieces of more vertices find their support by hill climbing on the hull graph */

/* ------------------------------------------------------------------ support functions */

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
int fc_separated(const Shape *A, const Shape *B, const double *n, double hi) {
    double a[3], b[3], nn[3] = {-n[0], -n[1], -n[2]};
    support(A, nn, a); support(B, n, b);
    double gap = dot3(n, a) - dot3(n, b);
    return gap > 0 && gap * gap > hi * hi * dot3(n, n) && hi >= 0;
}

/* 1: farther apart than hi; 0: closer than lo (or overlapping by more than -lo); -1: undecided.
 * axis (3 numbers, or NULL) receives a direction that separates them by more than hi on 1, else 0. */
int fc_gjk(const Shape *A, const Shape *B, double lo, double hi, const double *guess, double *axis) {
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
