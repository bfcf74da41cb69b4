/* droptest.h -- measured drop tests of a cushion and the model's side of the comparison.
 *
 * A *validation case* (YAML, docs/validation.md) names a cushion file and lists drop tests: for
 * each its CSV record, the impactor, the measured impact velocity, the vent setting and which
 * columns hold the ground reaction force, the impactor's acceleration and the chamber
 * pressures.  This module
 *
 *   - loads the case (cu_validation_load), with every error at FILE:LINE:COLUMN;
 *   - reads a record (cu_droptest_read): units from the header or the case file, converted to
 *     SI; uniform sampling checked (gaps and an irregular clock are errors naming the lines);
 *     the pre-trigger baseline subtracted; the SAE J211 CFC filter applied (cfc.h); the onset
 *     found (first crossing of a threshold, the alignment rule of docs/validation.md), the peak,
 *     the end of the pulse and the comparison window;
 *   - simulates a test with a given cushion and puts the result on the record's time grid,
 *     filtered with the same filter and aligned by the same onset rule (cu_droptest_simulate);
 *   - writes synthetic records from the model with known parameters, noise, mains hum, sensor
 *     offsets and a pre-trigger baseline (cu_droptest_synthesize), for tests and for the
 *     bundled example.
 *
 * Channels are in SI: ground force N (the force plate under the cushion, tared with the cushion
 * on it), impactor acceleration m/s^2 (what an accelerometer on the impactor reads: the
 * specific contact force, 0 in free fall, +1 g at rest on the cushion), chamber pressures Pa as
 * the rise over the pressure before the impact.
 */
#ifndef CU_DROPTEST_H
#define CU_DROPTEST_H

#include <stddef.h>

#include "cfc.h"
#include "config.h"
#include "error.h"
#include "simulate.h"
#include "yamlio.h"

/* Channels: 0 ground force, 1 acceleration, 2 + i pressure of chamber i. */
enum { CU_DT_GROUND_FORCE = 0, CU_DT_ACCEL = 1, CU_DT_PRESSURE = 2 };
#define CU_DT_MAX_CH (2 + CU_MAX_CHAMBERS)

/* Standard gravity: an acceleration column in "g" is in multiples of it (accelerometers are
 * calibrated in g_n, whatever the local gravity). */
#define CU_DT_G_STANDARD 9.80665

typedef enum { CU_DT_WEIGHT_PEAK = 0, CU_DT_WEIGHT_NONE } cu_dt_weighting;

/* A length given either as a fraction of the pulse duration or in seconds. */
typedef struct {
    int is_fraction;
    double value;
} cu_dt_span;

/* Where something was written in the case file, for messages about the data. */
typedef struct {
    int line, column;
    char field[CU_YPATH_MAX];
} cu_dt_where;

typedef struct {
    char name[CU_NAME_MAX];
    char data_path[CU_PATH_MAX]; /* resolved against the case file's directory */
    char data_rel[CU_PATH_MAX];  /* as written in the case file */
    cu_impactor impactor;
    double impact_velocity_m_s;  /* measured, vertical, at first contact */
    double vent_area_m2;         /* resolved against the case's cushion */
    double vent_opening;         /* as written, or NaN when given as an area */
    double pos_x_m, pos_y_m;     /* impact point from the centre */
    char col[CU_DT_MAX_CH][CU_NAME_MAX]; /* column names; "" = not recorded */
    char unit[CU_DT_MAX_CH][64];         /* unit from the case file; "" = the header must give it */
    cu_dt_where where;                   /* the test's entry */
    cu_dt_where col_where[CU_DT_MAX_CH]; /* each column name's entry (merged case/test) */
} cu_droptest;

typedef struct {
    char name[CU_NAME_MAX];
    char path[CU_PATH_MAX];         /* the case file */
    char cushion_path[CU_PATH_MAX]; /* resolved cushion file ("" when inline) */
    char cushion_rel[CU_PATH_MAX];  /* as written ("" when inline) */
    cu_cushion cushion;             /* nominal (before calibration) */
    cu_ambient ambient;
    cu_solver_opts solver;
    double cfc;                     /* channel frequency class; 0 = no filter */
    cu_cfc_padding padding;
    double baseline_s;              /* pre-trigger baseline length; 0 = none subtracted */
    double onset_fraction;          /* onset threshold as a fraction of the peak */
    double onset_noise_factor;      /* ... and at least this many noise sd of the baseline */
    double onset_refine_s;          /* the model's shift is refined by least squares within +- this; 0 = off */
    double end_fraction;            /* pulse end: back to m g + end_fraction (peak - m g) */
    cu_dt_span before, after;       /* the window around [onset, pulse end] */
    int fit_channel;                /* CU_DT_GROUND_FORCE or CU_DT_ACCEL */
    cu_dt_weighting weighting;
    size_t n_tests;
    cu_droptest *test;
} cu_validation;

/* Load a validation case (keys: docs/validation.md).  CU_EINPUT with file, line, column and
 * field on any problem; vc holds nothing to free after a failure. */
cu_status cu_validation_load(const char *path, cu_validation *vc, cu_error *err);
void cu_validation_free(cu_validation *vc);

/* Channel names as used in the case file, the JSON and messages: "ground_force",
 * "acceleration", "pressure_<chamber>" (buf gets it; returns buf). */
const char *cu_dt_channel_name(const cu_validation *vc, int ch, char *buf, size_t size);
/* SI unit of a channel: "N", "m/s^2", "Pa". */
const char *cu_dt_channel_unit(int ch);
/* Number of channels the case's cushion has (2 + chambers). */
int cu_dt_channel_count(const cu_validation *vc);

/* Factor from a unit as written (in a header or the case file) to the channel's SI unit.
 * "g" on the acceleration channel is CU_DT_G_STANDARD.  CU_EINPUT with a message naming the
 * dimension found when the unit does not fit the channel; err's location is left to the
 * caller (file, line, column are set to what is passed). */
cu_status cu_dt_unit_factor(int ch, const char *unit, double *factor, const char *file, int line,
                            int column, cu_error *err);

/* One test's record, on a uniform grid t_k = t0_s + k dt_s (record time, s). */
typedef struct {
    size_t n;
    double t0_s, dt_s;
    int has[CU_DT_MAX_CH];
    double *y[CU_DT_MAX_CH];         /* SI, baseline subtracted, filtered */
    double baseline[CU_DT_MAX_CH];   /* what was subtracted (SI) */
    double noise_sd[CU_DT_MAX_CH];   /* sd of the filtered channel over the baseline */
    double threshold;                /* onset level of the fit channel (SI) */
    double onset_s;                  /* record time of its first crossing */
    double peak, t_peak_s;           /* of the fit channel */
    double end_s;                    /* end of the pulse (record time) */
    int end_found;                   /* 0: the pulse did not end in the record (end_s = last sample) */
    size_t w0, w1;                   /* comparison window [w0, w1) in samples */
    size_t n_baseline;               /* samples whose mean was subtracted (0: none) */
    char note[2048];                 /* the file's leading comment lines, joined by '\n' */
} cu_dt_record;

/* Read, convert, check, filter and analyse test i's record.  CU_EINPUT naming the data file
 * (and the line) or the case file's entry; CU_ENOMEM; CU_EIO. */
cu_status cu_droptest_read(const cu_validation *vc, size_t i, cu_dt_record *rec, cu_error *err);
void cu_dt_record_free(cu_dt_record *rec);

/* What cu_droptest_read does once the CSV is parsed, on channels already in SI on the uniform
 * grid t_k = t0_s + k dt_s: baseline, filter, noise, onset, peak, pulse end, window.  raw[ch] is
 * NULL for a channel not recorded.  src names the data in messages; line[k] is the line of
 * sample k (NULL: 0, for records made in memory).  rec->note is left empty. */
cu_status cu_droptest_process(const cu_validation *vc, size_t i, double t0_s, double dt_s, size_t n,
                              const double *const raw[CU_DT_MAX_CH], const char *src, const int *line,
                              cu_dt_record *rec, cu_error *err);

/* The scene of test i on this cushion (the case's ambient and solver settings; max_time as
 * given).  Vents at the test's area; the impact velocity is the measured one. */
void cu_droptest_scene(const cu_validation *vc, size_t i, const cu_cushion *cushion, cu_scene *scene);

/* The model's side of one test, on the record's grid. */
typedef struct {
    int has[CU_DT_MAX_CH];
    double *y[CU_DT_MAX_CH];  /* n samples, the record's grid, filtered like the record */
    double crossing_s;        /* model time (from first contact) of the onset crossing */
    double refine_s;          /* least-squares correction of the onset alignment (within +- onset_refine_s) */
    int refine_at_limit;      /* the correction ended on its limit */
    double shift_s;           /* record time = model time + shift_s (onset - crossing + refine): contact time */
    cu_end_reason end;        /* how the simulation ended */
    double t_end_s;           /* model time of its end */
    int covers_window;        /* 0: it ended (ground contact, max_time) before the window did */
    double peak_ground_force_N, peak_force_N;
} cu_dt_sim;

/* Simulate test i with this cushion and put every channel the record has on its grid:
 * zero before first contact, the dense model output after, its last value held after the end
 * of the simulation (rest: the body lies still; separation: free flight, 0), then filtered
 * with the case's CFC filter, and shifted so that its onset crossing (same threshold as the
 * record) falls on the record's; then, when the case asks for it (onset.refine), the shift is
 * corrected within +- onset_refine_s to the least-squares best on the fit channel over the window
 * (golden-section search to 1e-8 s).  CU_ESOLVER when the simulation fails; CU_EINPUT when the
 * simulated channel never reaches the threshold. */
cu_status cu_droptest_simulate(const cu_validation *vc, size_t i, const cu_cushion *cushion,
                               const cu_dt_record *rec, cu_dt_sim *sim, cu_error *err);
void cu_dt_sim_free(cu_dt_sim *sim);

/* ---- synthetic records ---------------------------------------------------------------------- */

typedef struct {
    double rate_Hz;                  /* sampling rate */
    double pre_s;                    /* pre-trigger record before first contact */
    double length_s;                 /* whole record */
    unsigned long seed;              /* GSL mt19937 seed: the same seed gives the same file */
    double noise_sd[CU_DT_MAX_CH];   /* white Gaussian noise, SI */
    double offset[CU_DT_MAX_CH];     /* constant sensor offset, SI */
    double hum_amp[CU_DT_MAX_CH];    /* mains hum amplitude, SI */
    double hum_Hz;                   /* mains frequency */
    char unit[CU_DT_MAX_CH][64];     /* unit written in the header ("" = SI) */
    char decimals[CU_DT_MAX_CH];     /* digits after the point in that unit */
} cu_dt_synth_opts;

/* Sensible defaults: 10 kHz, 30 ms pre-trigger, 0.3 s, seed 1, force noise 3 N + 1.5 N hum at
 * 50 Hz + 4 N offset, acceleration 0.3 m/s^2 noise, pressure 15 Pa noise; SI units. */
void cu_dt_synth_opts_default(cu_dt_synth_opts *o);

/* Simulate test i with the `truth` cushion and write its record to the test's data file
 * (atomically), every channel the test names, with `note` (lines separated by '\n') as the
 * comment header ("# " is prepended to each line).  The contact time in the record is
 * pre_s plus a sub-sample offset drawn from the generator.  *contact_s (may be NULL) gets it. */
/* The same record in memory, in SI: raw[ch] (n samples each, allocated by the caller; NULL for
 * channels not wanted) gets channel ch of every channel the test names.  Same seed, same values
 * as the file (before its rounding to o->decimals). */
cu_status cu_droptest_synth_raw(const cu_validation *vc, size_t i, const cu_cushion *truth,
                                const cu_dt_synth_opts *o, size_t n, double *const raw[CU_DT_MAX_CH],
                                double *contact_s, cu_error *err);

cu_status cu_droptest_synthesize(const cu_validation *vc, size_t i, const cu_cushion *truth,
                                 const cu_dt_synth_opts *o, const char *note, double *contact_s,
                                 cu_error *err);

#endif
