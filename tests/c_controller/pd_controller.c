/* A contract-only controller FMU for the AerialArm plant, written independently of the
 * project's Rust FMUs: FMI 2.0 Co-Simulation in plain C, compiled by the tests with the
 * machine's gcc against the standard's headers (taken at build time from the fmi-sys
 * crate, never copied here).
 *
 * It declares exactly the controller contract of the README ("Bring your own controller")
 * minus the optional osc_amplitude and *_ref inputs, nothing else, so the studies must run
 * it without their project-specific controller settings. The law is a cascaded PD that
 * holds the pose measured when initialization ends: thrust from the z error, attitude set
 * point from the x error, u_r from the attitude error, tau from the link (Case-R) or motor
 * (Case-E) angle error, each with gravity compensation. Outputs depend on the inputs set at
 * the same instant (direct feedthrough), computed when they are read.
 *
 * Built with -DCRASH_AFTER=N it dereferences NULL in the (N+1)-th fmi2DoStep: the tests'
 * stand-in for a foreign FMU that crashes its host. It also exports pd_live_instances(),
 * the number of instances not yet freed, so that a test can see an instance leak. */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

enum { X1, Z1, TH1, TH12, TH1M, X1D, Z1D, TH1D, TH12D, TH1MD, N_IN };
enum { U_T = 10, U_R, TAU, X1_D, Z1_D, TH12_D, N_OUT_END };
enum { P_G = 20, P_M1, P_MM, P_M2, P_J1, P_J2, P_JM, P_D2X, P_D2Z, P_DEX, P_DEZ, P_DGX, P_DGZ,
       P_KE, P_TG, P_MO, P_OSC_PERIOD, N_REAL };
enum { B_ELASTIC = 0, B_KNOWN = 1, N_BOOL };
enum { I_TRAJECTORY = 0, N_INT };

typedef struct {
    fmi2CallbackFunctions cb;
    char name[64];
    fmi2Real r[N_REAL];
    fmi2Boolean b[N_BOOL];
    fmi2Integer i[N_INT];
    fmi2Real time;
    fmi2Real hold[3]; /* x1, z1, theta12 held */
    long steps;
} Pd;

static int live = 0;

/* Not part of FMI: lets a test count the instances a host forgot to free. */
__attribute__((visibility("default"))) int pd_live_instances(void) { return live; }

static void say(Pd *c, fmi2Status status, const char *text) {
    if (c->cb.logger)
        c->cb.logger(c->cb.componentEnvironment, c->name, status,
                     status == fmi2OK ? "info" : "error", "%s", text);
}

static void defaults(Pd *c) {
    static const fmi2Real table_one[] = {9.81, 1.0, 0.2, 0.3, 0.028, 0.004, 0.4100625,
                                         0.0, 0.2, 0.0, 0.2, 0.01, 0.05, 8.0};
    memset(c->r, 0, sizeof c->r);
    memcpy(&c->r[P_G], table_one, sizeof table_one);
    c->r[P_TG] = 2.67;
    c->r[P_MO] = 0.5;
    c->r[P_OSC_PERIOD] = 0.255;
}

static void control(const Pd *c, fmi2Real out[6]) {
    const fmi2Real *x = c->r, *p = c->r;
    fmi2Real ms = p[P_M1] + p[P_MM] + p[P_M2];
    if (c->b[B_KNOWN] && c->time >= p[P_TG]) ms += p[P_MO];
    fmi2Real g = p[P_G];
    fmi2Real ex = x[X1] - c->hold[0], ez = x[Z1] - c->hold[1];
    fmi2Real c1 = cos(x[TH1]);
    if (c1 < 0.5) c1 = 0.5;
    /* z points down: z'' = g - u_t cos(theta1) / ms. */
    fmi2Real u_t = ms * (g + 4.0 * ez + 4.0 * x[Z1D]) / c1;
    /* x'' = -sin(theta1) u_t / ms, about -g theta1 near hover. */
    fmi2Real th1_d = (1.0 * ex + 1.8 * x[X1D]) / g;
    if (th1_d > 0.3) th1_d = 0.3;
    if (th1_d < -0.3) th1_d = -0.3;
    fmi2Real s12 = sin(x[TH12]), c12 = cos(x[TH12]);
    fmi2Real g4 = p[P_M2] * g * (p[P_D2X] * c12 + p[P_D2Z] * s12);
    fmi2Real e12 = x[TH12] - c->hold[2], tau;
    if (c->b[B_ELASTIC]) {
        fmi2Real th1m_d = c->hold[2] + g4 / p[P_KE];
        tau = g4 - p[P_JM] * (60.0 * (x[TH1M] - th1m_d) + 16.0 * x[TH1MD]) - 0.5 * x[TH12D];
    } else {
        fmi2Real jl = p[P_J2] + p[P_JM] + p[P_M2] * (p[P_D2X] * p[P_D2X] + p[P_D2Z] * p[P_D2Z]);
        tau = g4 - jl * (100.0 * e12 + 20.0 * x[TH12D]);
    }
    /* theta1'' = (u_r - tau + u_t dGx) / J1. */
    fmi2Real u_r = tau - u_t * p[P_DGX]
                   - p[P_J1] * (150.0 * (x[TH1] - th1_d) + 24.0 * x[TH1D]);
    out[0] = u_t; out[1] = u_r; out[2] = tau;
    out[3] = c->hold[0]; out[4] = c->hold[1]; out[5] = c->hold[2];
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid,
                              fmi2String location, const fmi2CallbackFunctions *cb,
                              fmi2Boolean visible, fmi2Boolean logging) {
    (void)guid; (void)location; (void)visible; (void)logging;
    if (type != fmi2CoSimulation || cb == NULL) return NULL;
    Pd *c = calloc(1, sizeof *c);
    if (!c) return NULL;
    c->cb = *cb;
    snprintf(c->name, sizeof c->name, "%s", name ? name : "pd");
    defaults(c);
    live++;
    return c;
}

void fmi2FreeInstance(fmi2Component c) {
    if (c) { free(c); live--; }
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real value[]) {
    Pd *c = comp;
    char text[160];
    for (size_t k = 0; k < n; k++) {
        fmi2ValueReference v = vr[k];
        if (v >= N_REAL || (v >= N_IN && v < P_G)) {
            snprintf(text, sizeof text, "fmi2SetReal: value reference %u is not a settable "
                     "Real", v);
            say(c, fmi2Error, text);
            return fmi2Error;
        }
        if (!isfinite(value[k])) {
            snprintf(text, sizeof text, "value reference %u: %g is not finite", v, value[k]);
            say(c, fmi2Error, text);
            return fmi2Error;
        }
        if (v >= P_M1 && v <= P_JM && value[k] <= 0.0) {
            snprintf(text, sizeof text, "PD controller: mass/inertia (vr %u) = %g must be "
                     "positive", v, value[k]);
            say(c, fmi2Error, text);
            return fmi2Error;
        }
        c->r[v] = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                       fmi2Real value[]) {
    Pd *c = comp;
    fmi2Real out[6];
    control(c, out);
    for (size_t k = 0; k < n; k++) {
        fmi2ValueReference v = vr[k];
        if (v >= U_T && v < N_OUT_END) value[k] = out[v - U_T];
        else if (v < N_REAL) value[k] = c->r[v];
        else { say(c, fmi2Error, "fmi2GetReal: unknown value reference"); return fmi2Error; }
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean value[]) {
    Pd *c = comp;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= N_BOOL) { say(c, fmi2Error, "fmi2SetBoolean: unknown reference"); return fmi2Error; }
        c->b[vr[k]] = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                          fmi2Boolean value[]) {
    Pd *c = comp;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= N_BOOL) return fmi2Error;
        value[k] = c->b[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                          const fmi2Integer value[]) {
    Pd *c = comp;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= N_INT) { say(c, fmi2Error, "fmi2SetInteger: unknown reference"); return fmi2Error; }
        c->i[vr[k]] = value[k];
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t n,
                          fmi2Integer value[]) {
    Pd *c = comp;
    for (size_t k = 0; k < n; k++) {
        if (vr[k] >= N_INT) return fmi2Error;
        value[k] = c->i[vr[k]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol,
                               fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
    (void)tol_defined; (void)tol; (void)stop_defined; (void)stop;
    ((Pd *)c)->time = start;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
    Pd *c = comp;
    c->hold[0] = c->r[X1];
    c->hold[1] = c->r[Z1];
    c->hold[2] = c->r[TH12];
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Pd *c = comp;
    (void)no_prior;
    c->steps++;
#ifdef CRASH_AFTER
    if (c->steps > CRASH_AFTER) *(volatile int *)0 = 1; /* a foreign FMU's bug */
#endif
    if (!(h > 0.0)) { say(c, fmi2Error, "fmi2DoStep: step size must be positive"); return fmi2Error; }
    c->time = t + h;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component comp) {
    Pd *c = comp;
    defaults(c);
    return fmi2OK;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String k[]) {
    (void)c; (void)on; (void)n; (void)k;
    return fmi2OK;
}

/* What this FMU does not support: answered, never crashed on. */
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    (void)c; (void)vr; (void)v; return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) {
    (void)c; (void)s; (void)n; return fmi2Error;
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) {
    (void)c; (void)s; (void)b; (void)n; return fmi2Error;
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    (void)c; (void)b; (void)n; (void)s; return fmi2Error;
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz,
                                        const fmi2Real dv[], fmi2Real dz[]) {
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz; return fmi2Error;
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer o[], const fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error;
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer o[], fmi2Real v[]) {
    (void)c; (void)vr; (void)n; (void)o; (void)v; return fmi2Error;
}
fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status *v) {
    (void)c; (void)k; (void)v; return fmi2Discard;
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real *v) {
    (void)c; (void)k; (void)v; return fmi2Discard;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer *v) {
    (void)c; (void)k; (void)v; return fmi2Discard;
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean *v) {
    (void)c; (void)k; (void)v; return fmi2Discard;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String *v) {
    (void)c; (void)k; (void)v; return fmi2Discard;
}
