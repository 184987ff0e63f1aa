/* The Python type Checker: building it (robots, pieces, pairs, triangles) and asking it (verdict,
 * verdicts, between, row_between, link_frames, stats).  The geometry is in gjk.c, bvh.c, verdict.c
 * and edge.c; fastcheck.h holds the shared types. */
#include "fastcheck.h"

/* ------------------------------------------------------------------ buffers */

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

/* ------------------------------------------------------------------ asking */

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
    if (!out) out = fc_place_values(c, vals, n);
    if (vals != buf) free(vals);
    return out;
}

static PyObject *Checker_verdict(Checker *c, PyObject *row) {
    if (place(c, row) < 0) return NULL;
    return PyLong_FromLong(fc_decide(c));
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
        if (fc_place_values(c, rows + k * d, d) < 0) { free(codes); PyBuffer_Release(&b); return NULL; }
        int v = fc_decide(c);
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

/* row_between(a, b, t, quats int32[4 q], qeps) -> the edge's row at t as a list (see between). */
static PyObject *Checker_row_between(Checker *c, PyObject *args) {
    PyObject *oa, *ob, *oq;
    double t, qeps;
    if (!PyArg_ParseTuple(args, "OOdOd", &oa, &ob, &t, &oq, &qeps)) return NULL;
    Py_ssize_t d = PyObject_Length(oa);
    if (d < 0) return NULL;
    if (d > 1024) { PyErr_SetString(PyExc_ValueError, "row_between: rows of more than 1024 numbers"); return NULL; }
    double a[1024], b[1024], row[1024];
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
    fc_edge_row_at(a, b, d, t, quats, nq, qeps, row);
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
    double a[1024], b[1024];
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
    if (lo.len != 8 * nk || hi.len != 8 * nk) {
        PyErr_SetString(PyExc_ValueError, "between: cols, lo and hi differ in length");
        goto out;
    }
    if (nq > 64) { PyErr_SetString(PyExc_ValueError, "between: more than 64 quaternions"); goto out; }
    for (Py_ssize_t j = 0; j < nk; j++)
        if (cols[j] < 0 || cols[j] >= d) { PyErr_SetString(PyExc_ValueError, "between: a column past the row"); goto out; }
    for (Py_ssize_t j = 0; j < 4 * nq; j++)
        if (quats[j] < 0 || quats[j] >= d) { PyErr_SetString(PyExc_ValueError, "between: a column past the row"); goto out; }
    codes = (char *)malloc(m ? m : 1);
    if (!codes) { PyErr_NoMemory(); goto out; }
    Py_ssize_t n = fc_edge_codes(c, a, b, d, ts, m, cols, L, H, nk, quats, nq, qeps, codes);
    if (n < 0) goto out;
    res = PyBytes_FromStringAndSize(codes, n);
out:
    free(codes);
    PyBuffer_Release(&t); PyBuffer_Release(&k); PyBuffer_Release(&lo); PyBuffer_Release(&hi); PyBuffer_Release(&qb);
    return res;
}

/* ------------------------------------------------------------------ construction */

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
    free(c->tris);
    c->tris = copy_buffer(&b);
    PyBuffer_Release(&b);
    c->ntris = c->nnodes = 0;
    if (!c->tris) return PyErr_NoMemory();
    if (fc_index_triangles(c, t) < 0) return NULL;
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
