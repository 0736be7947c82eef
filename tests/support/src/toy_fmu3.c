/*
 * The toy FMU of toy_fmu.c as an FMI 3.0 co-simulation FMU (no physics), for the master's tests
 * of FMI 3.0 components, alone and mixed with FMI 2.0 ones. Value references as in toy_fmu.c:
 *   0 u (Float64 input)       1 y (Float64 output) = enabled ? k*u + c*t : 0, t = time after the step
 *   2 k (Float64 parameter)   3 c (Float64 parameter)
 *   4 fail_at (Float64 parameter, s): a step ending after it returns fail_status, with a log message
 *   5 fail_status (Int32 parameter: 2 = fmi3Discard, 3 = fmi3Error)
 *   6 steps (Int32 output)    7 enabled (Boolean input)   8 label (String parameter)
 * and, for what FMI 3.0 adds to fmi3DoStep:
 *   9 return_early_at (Float64 parameter, s): a step ending after it stops there, returning
 *     fmi3OK with earlyReturn = true and lastSuccessfulTime = return_early_at
 *  10 terminate_at (Float64 parameter, s): a step ending after it completes, returning fmi3OK with
 *     terminateSimulation = true
 *  11 time (the independent variable, s)
 * Only the functions the master calls are real; the rest of FMI 3.0's functions are exported
 * (an FMU must export them all) and return fmi3Error.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef uint32_t fmi3ValueReference;
typedef int fmi3Status;
typedef void (*fmi3LogMessageCallback)(void *env, fmi3Status status, const char *category, const char *message);

enum { OK = 0, WARNING = 1, DISCARD = 2, ERROR = 3, FATAL = 4 };

typedef struct {
    double u, y, k, c, fail_at, return_early_at, terminate_at, time;
    int32_t fail_status, steps;
    bool enabled;
    char label[64];
} ToyState;

typedef struct {
    ToyState s;
    void *env;
    fmi3LogMessageCallback log;
    char name[64];
    char message[256];
} Toy;

#define EXPORT __attribute__((visibility("default")))

#include <stdio.h>
#define LOG(t, status, cat, ...) \
    do { if ((t)->log) { snprintf((t)->message, sizeof (t)->message, __VA_ARGS__); (t)->log((t)->env, status, cat, (t)->message); } } while (0)

EXPORT const char *fmi3GetVersion(void) { return "3.0"; }
EXPORT fmi3Status fmi3SetDebugLogging(fmi3Instance c, bool on, size_t n, const char *const cats[]) {
    (void)c; (void)on; (void)n; (void)cats; return OK;
}

EXPORT fmi3Instance fmi3InstantiateCoSimulation(const char *name, const char *token, const char *res, bool visible,
                                                bool logging, bool event_mode, bool early_return_allowed,
                                                const fmi3ValueReference required[], size_t n_required, void *env,
                                                fmi3LogMessageCallback log, void *intermediate_update) {
    (void)visible; (void)logging; (void)required; (void)n_required; (void)intermediate_update;
    if (token == NULL || strcmp(token, "{toy3-token}") != 0) {
        if (log) log(env, ERROR, "logStatusError", "wrong instantiationToken");
        return NULL;
    }
    if (event_mode || early_return_allowed) {
        if (log) log(env, ERROR, "logStatusError", "the toy expects no event mode and no early return allowed");
        return NULL;
    }
    if (res == NULL || res[0] != '/' || res[strlen(res) - 1] != '/') {
        if (log) log(env, ERROR, "logStatusError", "resourcePath is not an absolute path ending in a slash");
        return NULL;
    }
    Toy *t = (Toy *)calloc(1, sizeof(Toy));
    t->env = env;
    t->log = log;
    strncpy(t->name, name ? name : "", sizeof t->name - 1);
    t->s.k = 1.0; t->s.c = 0.0; t->s.fail_at = 1e300; t->s.return_early_at = 1e300; t->s.terminate_at = 1e300;
    t->s.fail_status = DISCARD; t->s.enabled = true;
    strcpy(t->s.label, "toy");
    LOG(t, OK, "logEvents", "instantiated %s with %d%% of %s", t->name, 100, "nothing");
    return t;
}
EXPORT fmi3Instance fmi3InstantiateModelExchange(const char *a, const char *b, const char *c, bool d, bool e, void *f, void *g) {
    (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g; return NULL;
}
EXPORT fmi3Instance fmi3InstantiateScheduledExecution(const char *a, const char *b, const char *c, bool d, bool e, void *f, void *g, void *h, void *i, void *j) {
    (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g; (void)h; (void)i; (void)j; return NULL;
}

EXPORT void fmi3FreeInstance(fmi3Instance c) { free(c); }
static void compute(Toy *t) { t->s.y = t->s.enabled ? t->s.k * t->s.u + t->s.c * t->s.time : 0.0; }
EXPORT fmi3Status fmi3EnterInitializationMode(fmi3Instance c, bool td, double tol, double start, bool sd, double stop) {
    (void)td; (void)tol; (void)sd; (void)stop; ((Toy *)c)->s.time = start; return OK;
}
EXPORT fmi3Status fmi3ExitInitializationMode(fmi3Instance c) { compute((Toy *)c); return OK; }
EXPORT fmi3Status fmi3Terminate(fmi3Instance c) { (void)c; return OK; }
EXPORT fmi3Status fmi3Reset(fmi3Instance c) { Toy *t = (Toy *)c; t->s.time = 0; t->s.steps = 0; return OK; }

static double *real_ref(Toy *t, fmi3ValueReference vr) {
    switch (vr) { case 0: return &t->s.u; case 1: return &t->s.y; case 2: return &t->s.k;
                  case 3: return &t->s.c; case 4: return &t->s.fail_at; case 9: return &t->s.return_early_at;
                  case 10: return &t->s.terminate_at; case 11: return &t->s.time; default: return NULL; }
}
static int32_t *int_ref(Toy *t, fmi3ValueReference vr) {
    switch (vr) { case 5: return &t->s.fail_status; case 6: return &t->s.steps; default: return NULL; }
}
#define CHECK_SIZES(t, n, m) do { if ((n) != (m)) { LOG(t, ERROR, "logStatusError", "nValues %zu is not nValueReferences %zu", (size_t)(m), (size_t)(n)); return ERROR; } } while (0)
EXPORT fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, double v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { double *p = real_ref(t, vr[i]); if (!p) { LOG(t, ERROR, "logStatusError", "no Float64 with vr %u", vr[i]); return ERROR; } v[i] = *p; }
    return OK;
}
EXPORT fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const double v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { double *p = real_ref(t, vr[i]); if (!p || vr[i] == 1 || vr[i] == 11) { LOG(t, ERROR, "logStatusError", "cannot set Float64 vr %u", vr[i]); return ERROR; } *p = v[i]; }
    return OK;
}
EXPORT fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t n, int32_t v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { int32_t *p = int_ref(t, vr[i]); if (!p) return ERROR; v[i] = *p; }
    return OK;
}
EXPORT fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const int32_t v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { int32_t *p = int_ref(t, vr[i]); if (!p) return ERROR; *p = v[i]; }
    return OK;
}
EXPORT fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t n, bool v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { if (vr[i] != 7) return ERROR; v[i] = t->s.enabled; }
    return OK;
}
EXPORT fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const bool v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { if (vr[i] != 7) return ERROR; t->s.enabled = v[i]; }
    return OK;
}
EXPORT fmi3Status fmi3GetString(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const char *v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { if (vr[i] != 8) return ERROR; v[i] = t->s.label; }
    return OK;
}
EXPORT fmi3Status fmi3SetString(fmi3Instance c, const fmi3ValueReference vr[], size_t n, const char *const v[], size_t m) {
    Toy *t = (Toy *)c; CHECK_SIZES(t, n, m);
    for (size_t i = 0; i < n; i++) { if (vr[i] != 8) return ERROR; strncpy(t->s.label, v[i], sizeof t->s.label - 1); }
    return OK;
}

EXPORT fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState *state) {
    ToyState *s = (ToyState *)malloc(sizeof(ToyState)); *s = ((Toy *)c)->s; *state = s; return OK;
}
EXPORT fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState state) { ((Toy *)c)->s = *(ToyState *)state; return OK; }
EXPORT fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState *state) { (void)c; free(*state); *state = NULL; return OK; }
EXPORT fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState s, size_t *size) { (void)c; (void)s; *size = sizeof(ToyState); return OK; }
EXPORT fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState s, uint8_t bytes[], size_t size) {
    (void)c; if (size != sizeof(ToyState)) return ERROR; memcpy(bytes, s, size); return OK;
}
EXPORT fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const uint8_t bytes[], size_t size, fmi3FMUState *state) {
    (void)c; if (size != sizeof(ToyState)) return ERROR;
    ToyState *s = (ToyState *)malloc(sizeof(ToyState)); memcpy(s, bytes, size); *state = s; return OK;
}

EXPORT fmi3Status fmi3DoStep(fmi3Instance c, double t, double h, bool no_prior, bool *event_handling_needed,
                             bool *terminate_simulation, bool *early_return, double *last_successful_time) {
    (void)no_prior;
    Toy *toy = (Toy *)c;
    *event_handling_needed = false; *terminate_simulation = false; *early_return = false;
    *last_successful_time = toy->s.time;
    if (fabs(t - toy->s.time) > 1e-9 * (1.0 + fabs(t))) {
        LOG(toy, ERROR, "logStatusError", "communication point %.17g s is not the FMU's time %.17g s", t, toy->s.time);
        return ERROR;
    }
    if (t + h > toy->s.fail_at + 1e-12) {
        LOG(toy, toy->s.fail_status, toy->s.fail_status == DISCARD ? "logStatusDiscard" : "logStatusError",
            "cannot step past %g s", toy->s.fail_at);
        return toy->s.fail_status;
    }
    double end = t + h;
    if (end > toy->s.return_early_at + 1e-12) {
        end = toy->s.return_early_at;
        *early_return = true;
        LOG(toy, OK, "logEvents", "returning early at %g s", end);
    }
    toy->s.time = end;
    toy->s.steps += 1;
    compute(toy);
    *last_successful_time = end;
    if (end > toy->s.terminate_at + 1e-12) {
        *terminate_simulation = true;
        LOG(toy, OK, "logEvents", "asking to terminate after %g s", toy->s.terminate_at);
    }
    return OK;
}

/* The rest of FMI 3.0's functions: exported, never called by the master, fmi3Error. */
#define UNSUPPORTED(name) EXPORT fmi3Status name(void) { return ERROR; }
UNSUPPORTED(fmi3EnterEventMode)
UNSUPPORTED(fmi3GetFloat32) UNSUPPORTED(fmi3GetInt8) UNSUPPORTED(fmi3GetUInt8) UNSUPPORTED(fmi3GetInt16)
UNSUPPORTED(fmi3GetUInt16) UNSUPPORTED(fmi3GetUInt32) UNSUPPORTED(fmi3GetInt64) UNSUPPORTED(fmi3GetUInt64)
UNSUPPORTED(fmi3GetBinary) UNSUPPORTED(fmi3GetClock)
UNSUPPORTED(fmi3SetFloat32) UNSUPPORTED(fmi3SetInt8) UNSUPPORTED(fmi3SetUInt8) UNSUPPORTED(fmi3SetInt16)
UNSUPPORTED(fmi3SetUInt16) UNSUPPORTED(fmi3SetUInt32) UNSUPPORTED(fmi3SetInt64) UNSUPPORTED(fmi3SetUInt64)
UNSUPPORTED(fmi3SetBinary) UNSUPPORTED(fmi3SetClock)
UNSUPPORTED(fmi3GetNumberOfVariableDependencies) UNSUPPORTED(fmi3GetVariableDependencies)
UNSUPPORTED(fmi3GetDirectionalDerivative) UNSUPPORTED(fmi3GetAdjointDerivative)
UNSUPPORTED(fmi3EnterConfigurationMode) UNSUPPORTED(fmi3ExitConfigurationMode)
UNSUPPORTED(fmi3GetIntervalDecimal) UNSUPPORTED(fmi3GetIntervalFraction) UNSUPPORTED(fmi3GetShiftDecimal)
UNSUPPORTED(fmi3GetShiftFraction) UNSUPPORTED(fmi3SetIntervalDecimal) UNSUPPORTED(fmi3SetIntervalFraction)
UNSUPPORTED(fmi3SetShiftDecimal) UNSUPPORTED(fmi3SetShiftFraction) UNSUPPORTED(fmi3EvaluateDiscreteStates)
UNSUPPORTED(fmi3UpdateDiscreteStates) UNSUPPORTED(fmi3EnterContinuousTimeMode) UNSUPPORTED(fmi3CompletedIntegratorStep)
UNSUPPORTED(fmi3SetTime) UNSUPPORTED(fmi3SetContinuousStates) UNSUPPORTED(fmi3GetContinuousStateDerivatives)
UNSUPPORTED(fmi3GetEventIndicators) UNSUPPORTED(fmi3GetContinuousStates) UNSUPPORTED(fmi3GetNominalsOfContinuousStates)
UNSUPPORTED(fmi3GetNumberOfEventIndicators) UNSUPPORTED(fmi3GetNumberOfContinuousStates) UNSUPPORTED(fmi3EnterStepMode)
UNSUPPORTED(fmi3GetOutputDerivatives) UNSUPPORTED(fmi3ActivateModelPartition)
