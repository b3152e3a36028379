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

static PyObject *py_exp(PyObject *self, PyObject *args) { return apply_unary(args, exp); }
static PyObject *py_tanh(PyObject *self, PyObject *args) { return apply_unary(args, tanh); }
static PyObject *py_sin(PyObject *self, PyObject *args) { return apply_unary(args, sin); }
static PyObject *py_log(PyObject *self, PyObject *args) { return apply_unary(args, log); }

static PyMethodDef methods[] = {
    {"exp", py_exp, METH_VARARGS, "exp(src, dst): dst[i] = libm exp(src[i])"},
    {"tanh", py_tanh, METH_VARARGS, "tanh(src, dst): dst[i] = libm tanh(src[i])"},
    {"sin", py_sin, METH_VARARGS, "sin(src, dst): dst[i] = libm sin(src[i])"},
    {"log", py_log, METH_VARARGS, "log(src, dst): dst[i] = libm log(src[i])"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_libm", NULL, -1, methods};

PyMODINIT_FUNC PyInit__libm(void) { return PyModule_Create(&module); }
