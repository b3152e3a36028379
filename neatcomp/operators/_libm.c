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

/* The length of a well-formed spec at ``spec`` (at most ``avail`` ints), with its slot
 * count and parameter count; -1 if it is not one: every source slot before its node, the
 * output a node. */
static Py_ssize_t check_spec(const int *spec, Py_ssize_t avail, int *n_slots,
                             Py_ssize_t *n_params) {
    if (avail < 4) return -1;
    int n_in = spec[0], n_nodes = spec[1], out_slot = spec[2];
    if (n_in < 0 || n_nodes < 0 || out_slot < n_in || out_slot >= n_in + n_nodes) return -1;
    Py_ssize_t pos = 4, k_params = 0;
    for (int k = 0; k < n_nodes; k++) {
        if (pos + 2 > avail || spec[pos] < 0 || spec[pos] >= A_COUNT || spec[pos + 1] < 0)
            return -1;
        int links = spec[pos + 1];
        if (pos + 2 + links > avail) return -1;
        for (int j = 0; j < links; j++) {
            int src = spec[pos + 2 + j];
            if (src < 0 || src >= n_in + k) return -1;
        }
        k_params += 2 + links;
        pos += 2 + links;
    }
    *n_slots = n_in + n_nodes;
    *n_params = k_params;
    return pos;
}

/* One network (a checked spec, its parameters w) on M values: input i at x + i * stride,
 * output to out. ``slot`` has a BLOCK buffer per slot; s and comp are BLOCK long. */
static void run_network(const int *spec, const double *w, const double *x, Py_ssize_t stride,
                        double *out, Py_ssize_t M, double **slot, double *s, double *comp) {
    int n_in = spec[0], n_nodes = spec[1], out_slot = spec[2], compensated = spec[3];
    for (Py_ssize_t m0 = 0; m0 < M; m0 += BLOCK) {
        Py_ssize_t b = (M - m0 < BLOCK) ? M - m0 : BLOCK;
        for (int i = 0; i < n_in; i++)
            memcpy(slot[i], x + (Py_ssize_t)i * stride + m0, sizeof(double) * (size_t)b);
        Py_ssize_t p = 4, c = 0;
        for (int k = 0; k < n_nodes; k++) {
            int code = spec[p], links = spec[p + 1];
            sum_block(spec + p + 2, links, w + c + 2, slot, compensated, s, comp, b);
            activate_block(code, w[c], w[c + 1], s, slot[n_in + k], b);
            p += 2 + links;
            c += 2 + links;
        }
        memcpy(out + m0, slot[out_slot], sizeof(double) * (size_t)b);
    }
}

/* Work buffers for networks of up to n_slots slots: slot pointers, then s and comp. */
static double *work_buffers(int n_slots, double ***slot) {
    double *buf = (double *)PyMem_Malloc(sizeof(double) * BLOCK * (size_t)(n_slots + 2));
    *slot = (double **)PyMem_Malloc(sizeof(double *) * (size_t)(n_slots > 0 ? n_slots : 1));
    if (buf == NULL || *slot == NULL) {
        PyMem_Free(buf);
        PyMem_Free(*slot);
        *slot = NULL;
        return NULL;
    }
    for (int i = 0; i < n_slots; i++) (*slot)[i] = buf + (Py_ssize_t)i * BLOCK;
    return buf;
}

/* The end of a call: the work buffers freed and the n argument buffers released, then None,
 * or NULL with a ValueError (msg) where the arguments disagreed (!ok), or a MemoryError
 * where the work buffers could not be had. */
static PyObject *finish(Py_buffer *b, int n, double *buf, double **slot, int ok,
                        const char *msg) {
    PyMem_Free(buf);
    PyMem_Free(slot);
    for (int i = 0; i < n; i++) PyBuffer_Release(&b[i]);
    if (!ok) {
        PyErr_SetString(PyExc_ValueError, msg);
        return NULL;
    }
    if (buf == NULL) return PyErr_NoMemory();
    Py_RETURN_NONE;
}

static PyObject *py_network(PyObject *self, PyObject *args) {
    Py_buffer b[4]; /* spec, params, inputs, out */
    Py_buffer *spec_b = &b[0], *par_b = &b[1], *in_b = &b[2], *out_b = &b[3];
    Py_ssize_t R, K, Rin, M;
    if (!PyArg_ParseTuple(args, "y*y*y*w*nnnn", spec_b, par_b, in_b, out_b, &R, &K, &Rin, &M))
        return NULL;
    const int *spec = (const int *)spec_b->buf;
    Py_ssize_t n_spec = spec_b->len / (Py_ssize_t)sizeof(int), n_params = 0;
    int n_slots = 0;
    int ok = check_spec(spec, n_spec, &n_slots, &n_params) == n_spec && n_params == K
             && (Rin == 1 || Rin == R) && par_b->len == (Py_ssize_t)sizeof(double) * R * K
             && in_b->len == (Py_ssize_t)sizeof(double) * spec[0] * Rin * M
             && out_b->len == (Py_ssize_t)sizeof(double) * R * M;
    double **slot = NULL;
    double *buf = ok ? work_buffers(n_slots, &slot) : NULL;
    const char *bad = "network: spec, params, inputs and out disagree";
    if (buf == NULL) return finish(b, 4, buf, slot, ok, bad);
    double *s = buf + (Py_ssize_t)n_slots * BLOCK, *comp = s + BLOCK;
    const double *params = (const double *)par_b->buf, *inputs = (const double *)in_b->buf;
    double *out = (double *)out_b->buf;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t r = 0; r < R; r++)
        run_network(spec, params + r * K, inputs + (Rin == 1 ? 0 : r) * M, Rin * M,
                    out + r * M, M, slot, s, comp);
    Py_END_ALLOW_THREADS
    return finish(b, 4, buf, slot, 1, bad);
}

/* Many networks of different structures, one per row: row r runs the spec at
 * specs[spec_at[r]] with the parameters at params[param_at[r]] on its own inputs, row r of
 * (n_in, R, M), to row r of out (R, M). The same arithmetic as ``network``, value for value. */
static PyObject *py_networks(PyObject *self, PyObject *args) {
    Py_buffer b[6]; /* specs, spec_at, params, param_at, inputs, out */
    Py_buffer *spec_b = &b[0], *sat_b = &b[1], *par_b = &b[2], *pat_b = &b[3], *in_b = &b[4],
              *out_b = &b[5];
    Py_ssize_t R, M, n_in;
    if (!PyArg_ParseTuple(args, "y*y*y*y*y*w*nnn", spec_b, sat_b, par_b, pat_b, in_b, out_b,
                          &R, &M, &n_in))
        return NULL;
    const int *specs = (const int *)spec_b->buf;
    const long long *spec_at = (const long long *)sat_b->buf, *param_at = (const long long *)pat_b->buf;
    Py_ssize_t n_spec = spec_b->len / (Py_ssize_t)sizeof(int);
    Py_ssize_t n_par = par_b->len / (Py_ssize_t)sizeof(double);
    int ok = R >= 0 && M >= 0 && sat_b->len == (Py_ssize_t)sizeof(long long) * R
             && pat_b->len == (Py_ssize_t)sizeof(long long) * R
             && in_b->len == (Py_ssize_t)sizeof(double) * n_in * R * M
             && out_b->len == (Py_ssize_t)sizeof(double) * R * M;
    int max_slots = 0;
    for (Py_ssize_t r = 0; ok && r < R; r++) {  /* check every row's spec and parameters */
        int n_slots = 0;
        Py_ssize_t n_params = 0;
        ok = spec_at[r] >= 0 && spec_at[r] < n_spec && param_at[r] >= 0
             && check_spec(specs + spec_at[r], n_spec - spec_at[r], &n_slots, &n_params) > 0
             && specs[spec_at[r]] == n_in && param_at[r] + n_params <= n_par;
        if (n_slots > max_slots) max_slots = n_slots;
    }
    double **slot = NULL;
    double *buf = ok ? work_buffers(max_slots, &slot) : NULL;
    const char *bad = "networks: specs, params, inputs and out disagree";
    if (buf == NULL) return finish(b, 6, buf, slot, ok, bad);
    double *s = buf + (Py_ssize_t)max_slots * BLOCK, *comp = s + BLOCK;
    const double *params = (const double *)par_b->buf, *inputs = (const double *)in_b->buf;
    double *out = (double *)out_b->buf;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t r = 0; r < R; r++)
        run_network(specs + spec_at[r], params + param_at[r], inputs + r * M, R * M,
                    out + r * M, M, slot, s, comp);
    Py_END_ALLOW_THREADS
    return finish(b, 6, buf, slot, 1, bad);
}

/* argmax_a max_g v[g * A + a] as numpy's ``v.max(axis=-2).argmax(axis=-1)`` gives it: a NaN
 * in a column makes that column's max NaN, and argmax takes the first NaN column, else the
 * first column of the largest max. */
static long long greedy_action(const double *v, int G, int A) {
    long long best = 0;
    double best_v = 0.0;
    for (int a = 0; a < A; a++) {
        double m = v[a];
        int nan = isnan(m);
        for (int g = 1; g < G && !nan; g++) {
            double x = v[(Py_ssize_t)g * A + a];
            if (isnan(x)) nan = 1;
            else if (x > m) m = x;
        }
        if (nan) return a;
        if (a == 0 || m > best_v) {
            best = a;
            best_v = m;
        }
    }
    return best;
}

/* Sampled episodes whose greedy actions come from networks, each network asked only at the
 * (policy row, state) pairs its episodes reach (neatcomp.evaluate.rollout_networks). Row r
 * belongs to network row_genome[r], whose inputs at state s are q[row_inputs[r, i], s] (G*A
 * values each); spec_at -1 is a network whose output is never evaluated (all 0.0). The
 * action of each pair is cached in table (R * S, -1 where unknown). Each episode steps until
 * it terminates or reaches H steps, its return the left-to-right sum of its rewards. The
 * networks' arithmetic is ``networks``', value for value. */
static PyObject *py_rollout_networks(PyObject *self, PyObject *args) {
    Py_buffer b[17];
    Py_buffer *spec_b = &b[0], *sat_b = &b[1], *par_b = &b[2], *pat_b = &b[3], *q_b = &b[4],
              *rg_b = &b[5], *ri_b = &b[6], *tgt_b = &b[7], *term_b = &b[8], *dyn_b = &b[9],
              *u_b = &b[10], *er_b = &b[11], *st_b = &b[12], *tab_b = &b[13], *ret_b = &b[14],
              *suc_b = &b[15], *len_b = &b[16];
    Py_ssize_t S, G, A, n_in, H;
    int deterministic;
    double step_r, desired_r, undesired_r;
    if (!PyArg_ParseTuple(args, "y*y*y*y*y*y*y*y*y*y*y*y*y*w*w*w*w*nnnnnpddd", spec_b, sat_b,
                          par_b, pat_b, q_b, rg_b, ri_b, tgt_b, term_b, dyn_b, u_b, er_b, st_b,
                          tab_b, ret_b, suc_b, len_b, &S, &G, &A, &n_in, &H, &deterministic,
                          &step_r, &desired_r, &undesired_r))
        return NULL;
    const int *specs = (const int *)spec_b->buf;
    const long long *spec_at = (const long long *)sat_b->buf;
    const long long *param_at = (const long long *)pat_b->buf;
    const double *params = (const double *)par_b->buf, *q = (const double *)q_b->buf;
    const long long *row_genome = (const long long *)rg_b->buf;
    const long long *row_inputs = (const long long *)ri_b->buf;
    const unsigned char *target = (const unsigned char *)tgt_b->buf;
    const long long *terminal = (const long long *)term_b->buf;
    const long long *next_state = (const long long *)dyn_b->buf;
    const double *cdf = (const double *)dyn_b->buf, *uni = (const double *)u_b->buf;
    const long long *ep_row = (const long long *)er_b->buf, *start = (const long long *)st_b->buf;
    long long *table = (long long *)tab_b->buf, *length = (long long *)len_b->buf;
    double *ret = (double *)ret_b->buf;
    unsigned char *success = (unsigned char *)suc_b->buf;
    const Py_ssize_t M = G * A, L = (Py_ssize_t)sizeof(long long), D = (Py_ssize_t)sizeof(double);
    const Py_ssize_t P = sat_b->len / L, R = rg_b->len / L, E = er_b->len / L;
    const Py_ssize_t T = (M > 0 && S > 0) ? q_b->len / (D * S * M) : 0;
    const Py_ssize_t n_spec = spec_b->len / (Py_ssize_t)sizeof(int), n_par = par_b->len / D;
    int ok = S > 0 && G > 0 && A > 0 && n_in > 0 && H >= 0 && T > 0
             && q_b->len == D * T * S * M && pat_b->len == L * P && ri_b->len == L * R * n_in
             && tgt_b->len == R * G && term_b->len == L * S * A
             && dyn_b->len == (deterministic ? L * S * A : D * S * A * S)
             && (deterministic || u_b->len == D * E * H) && st_b->len == L * E
             && tab_b->len == L * R * S && ret_b->len == D * E && suc_b->len == E
             && len_b->len == L * E;
    int max_slots = 0;
    for (Py_ssize_t p = 0; ok && p < P; p++) {  /* every network's spec and parameters */
        if (spec_at[p] < 0) continue;
        int n_slots = 0;
        Py_ssize_t n_params = 0;
        ok = spec_at[p] < n_spec && param_at[p] >= 0
             && check_spec(specs + spec_at[p], n_spec - spec_at[p], &n_slots, &n_params) > 0
             && specs[spec_at[p]] == n_in && param_at[p] + n_params <= n_par;
        if (n_slots > max_slots) max_slots = n_slots;
    }
    for (Py_ssize_t r = 0; ok && r < R; r++) {
        ok = row_genome[r] >= 0 && row_genome[r] < P;
        for (Py_ssize_t i = 0; ok && i < n_in; i++)
            ok = row_inputs[r * n_in + i] >= 0 && row_inputs[r * n_in + i] < T;
    }
    for (Py_ssize_t k = 0; ok && k < S * A; k++)
        ok = terminal[k] >= -1 && terminal[k] < G
             && (!deterministic || (next_state[k] >= 0 && next_state[k] < S));
    for (Py_ssize_t k = 0; ok && !deterministic && k < S * A; k++)
        ok = cdf[k * S + S - 1] == 1.0;  /* so that a uniform in [0, 1) picks a state */
    for (Py_ssize_t k = 0; ok && !deterministic && k < E * H; k++) ok = uni[k] >= 0.0 && uni[k] < 1.0;
    for (Py_ssize_t e = 0; ok && e < E; e++)
        ok = ep_row[e] >= 0 && ep_row[e] < R && start[e] >= 0 && start[e] < S;
    for (Py_ssize_t k = 0; ok && k < R * S; k++) ok = table[k] < A;
    double **slot = NULL;
    double *buf = ok ? work_buffers(max_slots, &slot) : NULL;
    const char *bad = "rollout_networks: the arrays disagree";
    double *xin = buf ? (double *)PyMem_Malloc(sizeof(double) * (size_t)(M * (n_in + 1))) : NULL;
    if (buf == NULL || xin == NULL) {
        PyMem_Free(xin);
        if (xin == NULL && buf != NULL) {
            PyMem_Free(buf);
            buf = NULL;
        }
        return finish(b, 17, buf, slot, ok, bad);
    }
    double *s_buf = buf + (Py_ssize_t)max_slots * BLOCK, *comp = s_buf + BLOCK;
    double *values = xin + M * n_in;
    Py_BEGIN_ALLOW_THREADS
    for (Py_ssize_t e = 0; e < E; e++) {
        const long long r = ep_row[e];
        long long s = start[e], len = 0;
        double acc = 0.0;
        unsigned char hit = 0;
        for (Py_ssize_t step = 0; step < H; step++) {
            long long a = table[r * S + s];
            if (a < 0) {  /* this network's greedy action at s, once */
                const long long p = row_genome[r];
                if (spec_at[p] < 0) {
                    memset(values, 0, sizeof(double) * (size_t)M);
                } else {
                    for (Py_ssize_t i = 0; i < n_in; i++)
                        memcpy(xin + i * M, q + (row_inputs[r * n_in + i] * S + s) * M,
                               sizeof(double) * (size_t)M);
                    run_network(specs + spec_at[p], params + param_at[p], xin, M, values, M,
                                slot, s_buf, comp);
                }
                a = greedy_action(values, (int)G, (int)A);
                table[r * S + s] = a;
            }
            len++;
            const long long g = terminal[s * A + a];
            if (g >= 0) {
                hit = target[r * G + g];
                acc += hit ? desired_r : undesired_r;
                break;
            }
            acc += step_r;
            if (deterministic) {
                s = next_state[s * A + a];
            } else {
                const double u = uni[e * H + step], *row = cdf + (s * A + a) * S;
                long long n = 0;
                for (Py_ssize_t k = 0; k < S; k++) n += row[k] < u;
                s = n;
            }
        }
        ret[e] = acc;
        success[e] = hit;
        length[e] = len;
    }
    Py_END_ALLOW_THREADS
    PyMem_Free(xin);
    return finish(b, 17, buf, slot, 1, bad);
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
    {"networks", py_networks, METH_VARARGS,
     "networks(specs, spec_at, params, param_at, inputs, out, R, M, n_in): a network per row"},
    {"rollout_networks", py_rollout_networks, METH_VARARGS,
     "rollout_networks(...): sampled episodes acting greedily on networks (see evaluate.py)"},
    {NULL, NULL, 0, NULL}};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_libm", NULL, -1, methods};

PyMODINIT_FUNC PyInit__libm(void) { return PyModule_Create(&module); }
