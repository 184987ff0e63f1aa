/* The static obstacles' triangles: their unit normals, boxes and bounding volume hierarchy. */
#include "fastcheck.h"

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

/* Index the t triangles of c->tris (9 numbers each, world frame) for the verdict: normals, boxes,
 * the hierarchy; -1 with a Python exception on a non-finite coordinate or no memory. */
int fc_index_triangles(Checker *c, int t) {
    free(c->order); free(c->nodes); free(c->stack); free(c->tbox); free(c->normals);
    c->ntris = c->nnodes = 0;
    c->order = malloc((t ? t : 1) * sizeof(int));
    c->nodes = malloc((2 * t + 1) * sizeof(Node));
    c->stack = malloc((2 * t + 2) * sizeof(int));
    c->tbox = malloc((6 * t + 1) * sizeof(double));
    c->normals = malloc((3 * t + 1) * sizeof(double));
    if (!c->order || !c->nodes || !c->stack || !c->tbox || !c->normals) { PyErr_NoMemory(); return -1; }
    for (int i = 0; i < t; i++) {
        const double *x = c->tris + 9 * i;
        for (int k = 0; k < 9; k++)
            if (!isfinite(x[k])) { PyErr_SetString(PyExc_ValueError, "set_triangles: a coordinate is not finite"); return -1; }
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
    return 0;
}
