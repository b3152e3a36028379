/* Element-wise C-library maths over float64 buffers.
 *
 * neat-python's activations call Python's math module, i.e. the platform libm, one value at a
 * time. numpy's SIMD exp/tanh/log differ from libm by an ulp on some inputs, so a compiled
 * genome that must equal FeedForwardNetwork.activate bit for bit calls libm here instead,
 * in a plain loop (no -ffast-math, hence no vector variants).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <string.h>

typedef double (*unary_fn)(double);

static PyObject *apply_unary(PyObject *args, unary_fn fn) {
    Py_buffer src, dst;
    if (!PyArg_ParseTuple(args, "y*w*", &src, &dst)) return NULL;
    if (src.len != dst.len || src.len % sizeof(double) != 0) {
        PyBuffer_Release(&src);
        PyBuffer_Release(&dst);
        PyErr_SetString(PyExc_ValueError, "buffers must be float64 of equal length");
        return NULL;
    }
    const double *x = (const double *)src.buf;
    double *y = (double *)dst.buf;
    Py_ssize_t n = src.len / (Py_ssize_t)sizeof(double);
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t i = 0; i < n; i++) y[i] = fn(x[i]);
    Py_END_ALLOW_THREADS
    PyBuffer_Release(&src);
    PyBuffer_Release(&dst);
    Py_RETURN_NONE;
}

/* neat-python's activations, each exactly as its Python definition evaluates it:
 * ``max(lo, min(hi, k * z))`` keeps hi unless k*z < hi (NaN -> hi), then lo unless > lo. */
static double clamp60(double z) {
    z = (z < 60.0) ? z : 60.0;
    return (z > -60.0) ? z : -60.0;
}
static double act_sigmoid(double z) { return 1.0 / (1.0 + exp(-clamp60(5.0 * z))); }
static double act_tanh(double z) { return tanh(clamp60(2.5 * z)); }
static double act_sin(double z) { return sin(clamp60(5.0 * z)); }
static double act_softplus(double z) { return 0.2 * log(1.0 + exp(clamp60(5.0 * z))); }

static PyObject *py_sigmoid(PyObject *self, PyObject *args) { return apply_unary(args, act_sigmoid); }
static PyObject *py_act_tanh(PyObject *self, PyObject *args) { return apply_unary(args, act_tanh); }
static PyObject *py_act_sin(PyObject *self, PyObject *args) { return apply_unary(args, act_sin); }
static PyObject *py_softplus(PyObject *self, PyObject *args) { return apply_unary(args, act_softplus); }

static PyObject *py_exp(PyObject *self, PyObject *args) { return apply_unary(args, exp); }
static PyObject *py_tanh(PyObject *self, PyObject *args) { return apply_unary(args, tanh); }
static PyObject *py_sin(PyObject *self, PyObject *args) { return apply_unary(args, sin); }
static PyObject *py_log(PyObject *self, PyObject *args) { return apply_unary(args, log); }

/* A whole feed-forward network per call, each node's value computed as
 * neatcomp.operators.genome.network_outputs does it for the ``sum`` aggregation (and hence as
 * neat-python's FeedForwardNetwork.activate does): terms value * weight in link order, the
 * builtin sum's left-to-right addition from 0 (Python 3.12+: compensated), then
 * act(bias + response * s). Built with -ffp-contract=off, so no multiply-add is fused.
 * Each node is computed over a block of values before the next, so its loops vectorise.
 *
 * spec (int32): n_in, n_nodes, output slot, compensated (0/1), then per node: activation
 * code, n_links, the slots of its sources; slots 0..n_in-1 are the inputs, n_in + k node k.
 * params (R, K) float64, a row per network; inputs (n_in, Rin, M) with Rin 1 (shared by
 * every row) or R; out (R, M). */
enum { A_SIGMOID, A_TANH, A_SIN, A_RELU, A_SOFTPLUS, A_IDENTITY, A_ABS, A_CLAMPED, A_HAT,
       A_LELU, A_COUNT };

#define BLOCK 256 /* values per pass over the nodes: a node's block stays in L1 */

/* dst[m] = act(bias + response * s[m]) for one node over a block, one loop per code so that
 * the arithmetic ones vectorise; the libm ones call the C library once per value. */
static void activate_block(int code, double bias, double response, const double *s,
                           double *dst, Py_ssize_t b) {
    Py_ssize_t m;
    switch (code) {
    case A_SIGMOID: for (m = 0; m < b; m++) dst[m] = act_sigmoid(bias + response * s[m]); break;
    case A_TANH: for (m = 0; m < b; m++) dst[m] = act_tanh(bias + response * s[m]); break;
    case A_SIN: for (m = 0; m < b; m++) dst[m] = act_sin(bias + response * s[m]); break;
    case A_SOFTPLUS:
        for (m = 0; m < b; m++) dst[m] = act_softplus(bias + response * s[m]);
        break;
    case A_RELU:
        for (m = 0; m < b; m++) { double z = bias + response * s[m]; dst[m] = (z > 0.0) ? z : 0.0; }
        break;
    case A_IDENTITY: for (m = 0; m < b; m++) dst[m] = bias + response * s[m]; break;
    case A_ABS: for (m = 0; m < b; m++) dst[m] = fabs(bias + response * s[m]); break;
    case A_CLAMPED:
        for (m = 0; m < b; m++) dst[m] = fmax(fmin(bias + response * s[m], 1.0), -1.0);
        break;
    case A_HAT:
        for (m = 0; m < b; m++) {
            double v = 1.0 - fabs(bias + response * s[m]);
            dst[m] = (v > 0.0) ? v : 0.0;
        }
        break;
    default: /* A_LELU */
        for (m = 0; m < b; m++) {
            double z = bias + response * s[m];
            dst[m] = (z > 0.0) ? z : 0.005 * z;
        }
    }
}

/* s[m] = the builtin sum of the node's terms slot[src_j][m] * w[j] (from 0, left to right;
 * compensated as Python 3.12+ when asked), over a block. */
static void sum_block(const int *src, int links, const double *w, double *const *slot,
                      int compensated, double *s, double *comp, Py_ssize_t b) {
    Py_ssize_t m;
    if (links == 0) {
        for (m = 0; m < b; m++) s[m] = 0.0;
        return;
    }
    const double *x0 = slot[src[0]];
    for (m = 0; m < b; m++) s[m] = 0.0 + x0[m] * w[0];
    if (compensated)
        for (m = 0; m < b; m++) comp[m] = 0.0;
    for (int j = 1; j < links; j++) {
        const double *xj = slot[src[j]];
        double wj = w[j];
        if (!compensated) {
            for (m = 0; m < b; m++) s[m] = s[m] + xj[m] * wj;
            continue;
        }
        for (m = 0; m < b; m++) {
            double acc = s[m], t = xj[m] * wj, total = acc + t;
            comp[m] = comp[m] + ((fabs(acc) >= fabs(t)) ? (acc - total) + t : (t - total) + acc);
            s[m] = total;
        }
    }
    if (compensated)
        for (m = 0; m < b; m++)
            if (comp[m] != 0.0 && isfinite(comp[m])) s[m] = s[m] + comp[m];
}

static PyObject *py_network(PyObject *self, PyObject *args) {
    Py_buffer spec_b, par_b, in_b, out_b;
    Py_ssize_t R, K, Rin, M;
    if (!PyArg_ParseTuple(args, "y*y*y*w*nnnn", &spec_b, &par_b, &in_b, &out_b, &R, &K, &Rin,
                          &M))
        return NULL;
    const int *spec = (const int *)spec_b.buf;
    Py_ssize_t n_spec = spec_b.len / (Py_ssize_t)sizeof(int);
    int ok = n_spec >= 4;
    int n_in = ok ? spec[0] : 0, n_nodes = ok ? spec[1] : 0, out_slot = ok ? spec[2] : 0;
    int compensated = ok ? spec[3] : 0;
    /* check the spec once: every source slot before its node, the sizes as given */
    Py_ssize_t pos = 4, n_params = 0;
    for (int k = 0; ok && k < n_nodes; k++) {
        if (pos + 2 > n_spec || spec[pos] < 0 || spec[pos] >= A_COUNT || spec[pos + 1] < 0) {
            ok = 0;
            break;
        }
        int links = spec[pos + 1];
        if (pos + 2 + links > n_spec) { ok = 0; break; }
        for (int j = 0; j < links; j++) {
            int src = spec[pos + 2 + j];
            if (src < 0 || src >= n_in + k) ok = 0;
        }
        n_params += 2 + links;
        pos += 2 + links;
    }
    ok = ok && pos == n_spec && out_slot >= n_in && out_slot < n_in + n_nodes && n_params == K
         && (Rin == 1 || Rin == R) && par_b.len == (Py_ssize_t)sizeof(double) * R * K
         && in_b.len == (Py_ssize_t)sizeof(double) * n_in * Rin * M
         && out_b.len == (Py_ssize_t)sizeof(double) * R * M;
    int n_slots = n_in + n_nodes;
    /* one block per slot, then the sum and its compensation */
    double *buf = ok ? (double *)PyMem_Malloc(sizeof(double) * BLOCK * (size_t)(n_slots + 2))
                     : NULL;
    double **slot = ok ? (double **)PyMem_Malloc(sizeof(double *) * (size_t)n_slots) : NULL;
    if (!ok || buf == NULL || slot == NULL) {
        PyMem_Free(buf);
        PyMem_Free(slot);
        PyBuffer_Release(&spec_b); PyBuffer_Release(&par_b);
        PyBuffer_Release(&in_b); PyBuffer_Release(&out_b);
        if (!ok) {
            PyErr_SetString(PyExc_ValueError, "network: spec, params, inputs and out disagree");
            return NULL;
        }
        return PyErr_NoMemory();
    }
    for (int i = 0; i < n_slots; i++) slot[i] = buf + (Py_ssize_t)i * BLOCK;
    double *s = buf + (Py_ssize_t)n_slots * BLOCK, *comp = s + BLOCK;
    const double *params = (const double *)par_b.buf, *inputs = (const double *)in_b.buf;
    double *out = (double *)out_b.buf;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t r = 0; r < R; r++) {
        const double *w = params + r * K;
        const double *x = inputs + (Rin == 1 ? 0 : r) * M;
        for (Py_ssize_t m0 = 0; m0 < M; m0 += BLOCK) {
            Py_ssize_t b = (M - m0 < BLOCK) ? M - m0 : BLOCK;
            for (int i = 0; i < n_in; i++)
                memcpy(slot[i], x + (Py_ssize_t)i * Rin * M + m0, sizeof(double) * (size_t)b);
            Py_ssize_t p = 4, c = 0;
            for (int k = 0; k < n_nodes; k++) {
                int code = spec[p], links = spec[p + 1];
                sum_block(spec + p + 2, links, w + c + 2, slot, compensated, s, comp, b);
                activate_block(code, w[c], w[c + 1], s, slot[n_in + k], b);
                p += 2 + links;
                c += 2 + links;
            }
            memcpy(out + r * M + m0, slot[out_slot], sizeof(double) * (size_t)b);
        }
    }
    Py_END_ALLOW_THREADS
    PyMem_Free(buf);
    PyMem_Free(slot);
    PyBuffer_Release(&spec_b); PyBuffer_Release(&par_b);
    PyBuffer_Release(&in_b); PyBuffer_Release(&out_b);
    Py_RETURN_NONE;
}

static PyMethodDef methods[] = {
    {"exp", py_exp, METH_VARARGS, "exp(src, dst): dst[i] = libm exp(src[i])"},
    {"tanh", py_tanh, METH_VARARGS, "tanh(src, dst): dst[i] = libm tanh(src[i])"},
    {"sin", py_sin, METH_VARARGS, "sin(src, dst): dst[i] = libm sin(src[i])"},
    {"log", py_log, METH_VARARGS, "log(src, dst): dst[i] = libm log(src[i])"},
    {"sigmoid_activation", py_sigmoid, METH_VARARGS, "neat-python sigmoid_activation"},
    {"tanh_activation", py_act_tanh, METH_VARARGS, "neat-python tanh_activation"},
    {"sin_activation", py_act_sin, METH_VARARGS, "neat-python sin_activation"},
    {"softplus_activation", py_softplus, METH_VARARGS, "neat-python softplus_activation"},
    {"network", py_network, METH_VARARGS,
     "network(spec, params, inputs, out, R, K, Rin, M): whole sum-aggregated networks"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_libm", NULL, -1, methods};

PyMODINIT_FUNC PyInit__libm(void) { return PyModule_Create(&module); }
