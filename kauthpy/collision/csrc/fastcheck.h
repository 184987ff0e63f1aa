/* Compiled collision verdicts for the planners' hot path (see fastcheck.py): the shared types.
 *
 * One Checker holds robots (kinematic trees of links, each link a set of convex pieces given by
 * their vertices in the link frame), the static obstacles' triangles (world frame, in a bounding
 * volume hierarchy) and the robot piece pairs to test.  verdict(row) places the robots at a Conf
 * row (forward kinematics) and decides every pair with GJK: a piece against the triangles near it
 * (Kautham's FCL semantics: a piece wholly inside a closed obstacle mesh touches no triangle), and
 * the listed piece pairs.  It answers 1 (every pair is farther apart than touch + eps), 0 (some pair
 * is closer than touch - eps, or overlaps by more than eps - touch) or -1 (undecided: some pair is
 * within eps of touching and none collides for sure; the caller then asks its exact world).
 *
 * Sources: gjk.c (support mapping, GJK), bvh.c (the triangles' hierarchy), verdict.c (forward
 * kinematics, culling, the verdict), edge.c (an edge's rows), module.c (the Python type).
 */
#ifndef KAUTHPY_FASTCHECK_H
#define KAUTHPY_FASTCHECK_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "fc_math.h"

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

typedef struct {
    Piece *piece;         /* NULL: a triangle */
    const double *tri;    /* 9 numbers, world frame */
} Shape;

/* Does piece p's world box, grown by m, meet the box (lo, hi)? */
static inline int piece_box(const Piece *p, double m, const double *lo, const double *hi) {
    for (int i = 0; i < 3; i++) {
        double e = p->wh[i] + m;
        if (p->wc[i] + e < lo[i] || p->wc[i] - e > hi[i]) return 0;
    }
    return 1;
}

/* gjk.c: the distance tests of two convex shapes */
int fc_separated(const Shape *A, const Shape *B, const double *n, double hi);
int fc_gjk(const Shape *A, const Shape *B, double lo, double hi, const double *guess, double *axis);

/* bvh.c: the obstacles' triangles, their normals and bounding volume hierarchy */
int fc_index_triangles(Checker *c, int t);

/* verdict.c: the robots at a row, and the row's verdict */
int fc_place_values(Checker *c, const double *vals, Py_ssize_t n);
int fc_decide(Checker *c);

/* edge.c: the rows of an edge and their codes */
Py_ssize_t fc_edge_codes(Checker *c, const double *a, const double *b, Py_ssize_t d, const double *ts, Py_ssize_t m,
                         const int *cols, const double *lo, const double *hi, Py_ssize_t nk, const int *quats,
                         Py_ssize_t nq, double qeps, char *codes);
void fc_edge_row_at(const double *a, const double *b, Py_ssize_t d, double t, const int *quats, Py_ssize_t nq,
                    double qeps, double *row);

#endif
