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

static PyMethodDef methods[] = {
    {"exp", py_exp, METH_VARARGS, "exp(src, dst): dst[i] = libm exp(src[i])"},
    {"tanh", py_tanh, METH_VARARGS, "tanh(src, dst): dst[i] = libm tanh(src[i])"},
    {"sin", py_sin, METH_VARARGS, "sin(src, dst): dst[i] = libm sin(src[i])"},
    {"log", py_log, METH_VARARGS, "log(src, dst): dst[i] = libm log(src[i])"},
    {"sigmoid_activation", py_sigmoid, METH_VARARGS, "neat-python sigmoid_activation"},
    {"tanh_activation", py_act_tanh, METH_VARARGS, "neat-python tanh_activation"},
    {"sin_activation", py_act_sin, METH_VARARGS, "neat-python sin_activation"},
    {"softplus_activation", py_softplus, METH_VARARGS, "neat-python softplus_activation"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_libm", NULL, -1, methods};

PyMODINIT_FUNC PyInit__libm(void) { return PyModule_Create(&module); }
