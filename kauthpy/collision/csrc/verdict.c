/* The verdict of a Conf row: forward kinematics, then every piece pair and every piece against the
 * triangles near it, culled by spheres, boxes and oriented-box separating axes before GJK. */
#include "fastcheck.h"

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
    if (dot3(side, side) > 0 && fc_separated(&A, &B, side, hi)) return 1;
    double g[3] = {(tri[0] + tri[3] + tri[6]) / 3 - p->wc[0], (tri[1] + tri[4] + tri[7]) / 3 - p->wc[1],
                   (tri[2] + tri[5] + tri[8]) / 3 - p->wc[2]};
    c->n_gjk++;
    return fc_gjk(&A, &B, lo, hi, g, NULL);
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
    if (dot3(axis, axis) > 0 && fc_separated(&A, &B, axis, hi)) return 1;
    c->n_gjk++;
    return fc_gjk(&A, &B, lo, hi, g, axis);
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

/* The robots at a Conf row of n numbers: forward kinematics, the pieces' world spheres. */
int fc_place_values(Checker *c, const double *vals, Py_ssize_t n) {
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

/* 1, 0 or -1 for the row the robots were placed at. */
int fc_decide(Checker *c) {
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
