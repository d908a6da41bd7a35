/* strainwatch input/output: passage records (the "strainwatch-record 1" CSV dialect
 * of the README's Record formats), the simulator's truth files, atomic file writing and fast,
 * deterministic number formatting. */
#ifndef SW_IO_H
#define SW_IO_H

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "sw_core.h"

#define SW_ID_MAX 64

/* What a channel of a record measures, and the unit its values are in. */
typedef enum sw_channel_kind {
  SW_KIND_STRAIN,       /* microstrain, tension positive */
  SW_KIND_DISPLACEMENT, /* millimetres */
  SW_KIND_TEMPERATURE,  /* degrees Celsius */
  SW_KIND_ACCELERATION, /* m/s² */
} sw_channel_kind_t;
#define SW_KIND_COUNT 4
/* "strain", "displacement", "temperature", "acceleration". */
const char *sw_channel_kind_name(sw_channel_kind_t k);

/* One passage record of one span: a header and channels, strain in microstrain and
 * the other kinds in their units (sw_channel_kind_t). */
typedef struct sw_record {
  char bridge[SW_ID_MAX];
  unsigned span;
  char passage[SW_ID_MAX]; /* "2026-11-03T08:15:02Z-0042" */
  char start_utc[32];      /* "2026-11-03T08:15:02Z" */
  double rate_hz;
  char train[SW_ID_MAX]; /* declared train, "" if not given */
  double speed_mps;      /* declared speed, NAN if not given */
  double temperature_c;  /* the girder's measured temperature (°C, header temperature_c), NAN if not given */
  size_t n_channels;
  char (*channel)[SW_ID_MAX]; /* sensor ids */
  sw_channel_kind_t *kind;    /* n_channels; zeroed (all strain) by sw_record_create */
  size_t n_samples;
  double *ue; /* n_samples × n_channels, sample-major, in each channel's unit (strain: microstrain) */
} sw_record_t;

/* ---- reading CSV records ---- */

typedef enum sw_unit { SW_UNIT_MICROSTRAIN, SW_UNIT_STRAIN, SW_UNIT_NANOSTRAIN } sw_unit_t;

/* How a strain gauge bridge is wired (README, "Bridge units"): which arms hold
 * active gauges. Bending: gauges of opposite strain in adjacent arms; Poisson: the
 * second gauge of an arm pair across the member, strained -ν ε. */
typedef enum sw_bridge {
  SW_BRIDGE_NONE,         /* the channel is already strain */
  SW_BRIDGE_QUARTER,      /* one active gauge */
  SW_BRIDGE_HALF_BENDING, /* two, +ε and -ε, adjacent arms */
  SW_BRIDGE_HALF_POISSON, /* two, ε and -νε, adjacent arms */
  SW_BRIDGE_FULL_BENDING, /* four, ±ε */
  SW_BRIDGE_FULL_POISSON  /* four, ε in two opposite arms, -νε in the other two */
} sw_bridge_t;
#define SW_BRIDGE_COUNT 6
/* "none", "quarter", "half-bending", "half-poisson", "full-bending", "full-poisson". */
const char *sw_bridge_name(sw_bridge_t b);

/* Strain in microstrain from a bridge's output ratio r (V/V: output voltage over
 * excitation, positive when the active gauge of arm 1 is in tension) for gauge
 * factor gf and, for the Poisson bridges, Poisson's ratio nu. Exact for the
 * arrangement (quarter: ε = 4r / (GF (1 - 2r)); half-Poisson: 4r / (GF ((1+ν) -
 * 2r(1-ν))); full-Poisson: 2r / (GF ((1+ν) - r(1-ν))); bending bridges are linear:
 * 2r/GF and r/GF), or linearised (4r/GF, 4r/(GF(1+ν)), 2r/(GF(1+ν))). */
double sw_bridge_strain(sw_bridge_t b, double r, double gf, double nu, bool linearised);

/* A column of a logger's export and the sensor it carries: its name in the file
 * (with or without the unit in the name) or, in files without a column line, its
 * position; the sensor id and what the sensor measures; ignore: the column is
 * skipped (sensor and kind unused). A strain column may name its own unit (unit:
 * before the name's and the dialect's) and, for a bridge output ratio (V/V, mV/V),
 * the bridge that turns it into strain. */
typedef struct sw_column_map {
  char column[SW_ID_MAX];
  char sensor[SW_ID_MAX];
  sw_channel_kind_t kind;
  bool ignore;
  size_t index;       /* 1-based position in a file without a column line; 0: by name */
  char unit[16];      /* "": the name's or the dialect's */
  sw_bridge_t bridge; /* SW_BRIDGE_NONE: the column holds strain */
  double gauge_factor, poisson;
  bool linearised; /* the bridge's linearised formula instead of the exact one */
  bool invert;     /* the output ratio's sign turned round (a bridge wired the other way) */
} sw_column_map_t;

/* ---- MATLAB records (libmatio: MAT v5, compressed or not, and v7.3) ----
 * One passage a file. The layout names the variables (or struct fields, "rec.data",
 * at most SW_MAT_MAX_DEPTH names deep) that hold what a record needs; which labels
 * are which sensors is the dialect's column map (sw_record_map_columns). */
#define SW_MAT_MAX_DEPTH 4
typedef struct sw_mat_layout {
  char labels[SW_ID_MAX]; /* the channel labels: a cell array of strings, or a char matrix of one label a row
                           */
  char data[SW_ID_MAX];   /* the samples: a real numeric matrix, samples x channels (channels x samples is
                             taken when only that orientation matches the number of labels) */
  char rate[SW_ID_MAX];   /* a real numeric scalar, the sample rate in Hz; "" for none */
  char time[SW_ID_MAX];   /* a real numeric vector of the sample times in s (instead of rate); "" for none */
  char start[SW_ID_MAX];  /* the first sample's time: an ISO 8601 string or a MATLAB datenum (days, UTC);
                             "" for none */
  double rate_hz; /* the dialect's declared rate, used when neither rate nor time is named (0: none) */
} sw_mat_layout_t;

/* Most columns whose text, joined by one blank, makes a sample's time stamp. */
#define SW_DIALECT_MAX_TIME_COLUMNS 4

/* How a CSV export is laid out. The built-in "strainwatch-record 1" dialect is
 * sw_dialect_default(); others come from the configuration. */
typedef struct sw_dialect {
  char name[SW_ID_MAX];
  char delimiter;              /* ',', ';', '\t', or ' ' for runs of blanks and tabs */
  char decimal;                /* '.' or ',' */
  unsigned header_lines;       /* lines before the column line (besides comment lines) */
  char comment_prefix[8];      /* header lines start with it ("#"); "" for none */
  bool unit_in_names;          /* column names look like "name [unit]" */
  sw_unit_t unit;              /* of the strain columns unless the names say */
  char time_column[SW_ID_MAX]; /* numeric time column in seconds; "" if the file has none */
  /* time-stamp columns (instead of time_column): their text joined by one blank is
   * read with time_format ("" for ISO 8601) in the zone time_zone_s east of UTC;
   * stamps fix the sample rate (checked even within time_tolerance of a sample
   * interval) and, without a header field, the start */
  char time_columns[SW_DIALECT_MAX_TIME_COLUMNS][SW_ID_MAX];
  size_t n_time_columns;
  char time_format[64];
  int time_zone_s;
  double time_tolerance;       /* fraction of the sample interval; 0: the default 0.1 */
  bool ignore_unknown_columns; /* columns not in the map (nor time columns) are skipped, not refused */
  double rate_hz;         /* declared rate when there is no time column or header key (0: from the header) */
  unsigned span;          /* span when the file does not say (0: it must) */
  char bridge[SW_ID_MAX]; /* bridge when the file does not say ("": it must) */
  /* header keys that carry the passage's fields ("key: value" or "key=value") */
  char key_start[SW_ID_MAX], key_train[SW_ID_MAX], key_speed[SW_ID_MAX], key_passage[SW_ID_MAX];
  char key_span[SW_ID_MAX], key_rate[SW_ID_MAX], key_bridge[SW_ID_MAX], key_temperature[SW_ID_MAX];
  char sidecar_ext[16]; /* "" or the extension of a sidecar file with more "key: value" lines */
  size_t n_columns;
  const sw_column_map_t *columns; /* borrowed; NULL: column names are sensor ids */
  /* without a column map: the sensors of other kinds than strain by id (borrowed; the
   * configuration's), so a column named after a temperature sensor is a temperature
   * channel in degC (the header's unit is the strain's) */
  size_t n_sensor_kinds;
  const sw_column_map_t *sensor_kinds;
  /* files without a column line (the map's columns by index): the time column in
   * seconds by its 1-based position (0: none), and the sample rate from the first
   * header line that matches rate_from ("at %f Hz": the text around %f, blanks
   * before the rest free; "" for none) */
  size_t time_index;
  char rate_from[64];
  bool matlab;         /* a MATLAB file (mat below), not a CSV one */
  sw_mat_layout_t mat; /* where a MATLAB file holds the record */
} sw_dialect_t;

/* The "strainwatch-record 1" dialect (README, Record formats). */
void sw_dialect_default(sw_dialect_t *d);

/* Limits of a CSV record, so that no input makes the reader allocate without bound:
 * at most SW_RECORD_MAX_CHANNELS columns, SW_RECORD_MAX_SAMPLES rows and
 * SW_RECORD_MAX_VALUES strain values (rows x channels, checked from the lines
 * present before the values are allocated: 512 MiB of float64, as for HDF5), lines of
 * at most SW_RECORD_MAX_LINE_BYTES, files of at most SW_RECORD_MAX_BYTES (refused
 * from their size, before anything is read). Reading a record takes its file's bytes
 * plus 8 bytes a value (and 8 a row for the time column). A record of the preset is
 * 3.5 MB: 32 channels x 16000 samples. */
#define SW_RECORD_MAX_CHANNELS 4096
#define SW_RECORD_MAX_SAMPLES 4000000
#define SW_RECORD_MAX_VALUES ((size_t)1 << 26)
#define SW_RECORD_MAX_LINE_BYTES ((size_t)1 << 20)
#define SW_RECORD_MAX_BYTES (512ull << 20)

/* Parses a CSV record from memory (a file's bytes; label names it in messages).
 * Accepts a UTF-8 byte-order mark and CRLF line ends. Every problem is SW_EDATA with
 * "LABEL:LINE:COLUMN: what is wrong, what was expected". *out is the caller's
 * (sw_record_destroy). */
sw_status_t sw_record_parse_csv(sw_ctx_t *ctx, const char *data, size_t len, const char *label,
                                const sw_dialect_t *d, const char *sidecar, size_t sidecar_len,
                                sw_record_t **out);

/* A raw record (channels named by the file's labels, values as stored: a MATLAB
 * file's, sw_record_read_mat) in the dialect's terms, into *out: each label mapped to
 * its sensor by the column map (by name, or by the sensor ids without one), its kind,
 * its unit and bridge conversion; ignored columns dropped; bridge and span from the
 * dialect, the passage named by the start time. label names the file in messages:
 * "LABEL: label 'SG07': not in dialect D's column map ...". raw is left as it was. */
sw_status_t sw_record_map_columns(sw_ctx_t *ctx, const sw_record_t *raw, const sw_dialect_t *d,
                                  const char *label, sw_record_t **out);

/* Reads a whole file into memory (NUL-terminated), refusing more than max bytes
 * (SW_EDATA, from the file's size before reading) and anything but a regular file
 * (SW_ENOINPUT: a folder, a FIFO, a device; opened without blocking, so a FIFO with no
 * writer does not hang the caller). */
sw_status_t sw_file_read_all(sw_ctx_t *ctx, const char *path, size_t max, char **data, size_t *len);

/* ---- passage features: computed once at ingest (assess module), archived here ----
 * The type and its create/destroy live here, with the archive that stores them and
 * reads them back (sw_archive_put_passage, sw_archive_get_passages), and not with
 * the extraction (sw_extract_features, sw_assess.h): the modules are layered core →
 * config → model → sim → io → signal → assess → ..., io may not depend on assess, so
 * the type must live at or below io. This header is its one owner; assess includes
 * it and fills the features (src/assess/features.c). */

#define SW_MAX_AXLES 128
#define SW_MAX_VEHICLES 64 /* vehicles of a train */
#define SW_MAX_REF_POSITIONS 8

/* Per sensor of a passage. */
typedef struct sw_sensor_features {
  char id[SW_ID_MAX];
  bool faulty;           /* flat, clipped or dropping out: left out of this passage */
  char fault[64];        /* why ("flat", "clipped at 1999.9 ue", "dropout 3.1 s") */
  double peak_ue;        /* largest quasi-static strain in the forced stage, trend removed: the largest
                            compression (negative) for a gauge in compression */
  double area_ue_s;      /* quasi-static strain integrated over the passage (µε·s; NAN if not measured):
                            on a simply supported span Σ P_a/v times the influence-line area, so
                            its ratio between two states is the local section's, wherever the axles are */
  double mode_amp;       /* signed strain mode-shape amplitude at f1 (free vibration) */
  double mode_phase_rad; /* its phase */
  bool sign_disagrees;   /* its quasi-static strain has the other sign than its declared fibre implies */
  double offset_ue;      /* the gauge's zero level: the mean of the quiet record before the passage, as
                            read (µε; NAN: not measured, or stored before schema 9) */
  double noise_ue;       /* the rms of the quiet record around the passage less its trend (µε; NAN
                            likewise) */
} sw_sensor_features_t;

/* Per channel of another kind than strain (displacement, temperature, acceleration),
 * in its unit, trend not removed. */
typedef struct sw_aux_features {
  char id[SW_ID_MAX];
  sw_channel_kind_t kind;
  double peak;         /* the value farthest from quiet_median over the passage (t_enter_s − 0.2 s to
                          t_leave_s + 0.2 s); NAN without a quiet record before the passage */
  double mean;         /* mean over the passage */
  double quiet_median; /* median of the quiet record before the passage (up to 1 s before it) */
} sw_aux_features_t;

/* The fatigue counts of one detail in one passage (issue 20): the rainflow cycles of
 * its stress history as a histogram of the stress range on a logarithmic scale. Bin k
 * holds the ranges in [SW_FATIGUE_RANGE_MIN_MPA 10^(k/B), SW_FATIGUE_RANGE_MIN_MPA
 * 10^((k+1)/B)), B = SW_FATIGUE_BINS_PER_DECADE; the last bin also every range above
 * it; ranges below the first are not kept (on every curve of the codes they do no
 * damage worth a digit). Per bin the count (a half cycle counts 0.5) and the sum of
 * count × range, so a bin's mean range is exact and the counts of passages, periods
 * and years add up bin by bin. Ranges only: the S-N curves of the codes have no mean
 * stress term. */
#define SW_FATIGUE_BINS_PER_DECADE 40
#define SW_FATIGUE_RANGE_MIN_MPA 0.01
#define SW_FATIGUE_BINS 240 /* 0.01 MPa to 10 000 MPa */

typedef struct sw_fatigue_counts {
  char detail[SW_ID_MAX];
  bool counted;         /* false: nothing could be counted (path says why) */
  char path[192];       /* the strain-to-stress path ("gauge S16, E 210 GPa", "plane sections: ..."), or why
                           nothing was counted ("not counted: gauge S16 clipped at 1999.9 ue") */
  double cycles;        /* counted cycles, half cycles as 0.5 */
  double max_range_MPa; /* the largest range counted (0 when none) */
  double count[SW_FATIGUE_BINS];
  double range_sum_MPa[SW_FATIGUE_BINS];
} sw_fatigue_counts_t;

/* The bin of a stress range (MPa); SIZE_MAX below SW_FATIGUE_RANGE_MIN_MPA (and for
 * NaN); the last bin for every range above the scale. */
size_t sw_fatigue_bin(double range_MPa);
/* The lower edge of bin k (MPa). */
double sw_fatigue_bin_low(size_t k);
/* Adds count whole cycles (0.5: a half) of range_MPa to c. */
void sw_fatigue_counts_add_cycle(sw_fatigue_counts_t *c, double range_MPa, double count);
/* Adds the counts of src to dst (bin by bin; the largest range of both); dst's detail
 * and path stay. */
void sw_fatigue_counts_add(sw_fatigue_counts_t *dst, const sw_fatigue_counts_t *src);

/* SW_TRAIN_UNKNOWN (sw_core.h): the train of a passage measured from the strain alone. */

/* The influence-line sums of one passage of an identified train (issue 21; README,
 * "Weighing"): the normal equations of the span's influence lines as hat functions on
 * the nodes node_m (local x from the start bearing, ascending), from the quasi-static
 * strain of every usable sensor with the train's nominal axle loads at its fitted speed,
 * entry time and direction. Row k of the design holds r_g = Σ_a P_a φ_g(x_a(t_k)) (P in
 * kN), the same at every sensor, so A = Σ r rᵀ is shared; per sensor b = Σ r y, yy = Σ y²
 * (y in µε), and the configured model's line m(t) = Σ_a P_a G(x_a(t)) (µε) as mb = Σ m
 * y, mm = Σ m²; the girder's first-mode vibration, a nuisance per sensor, eliminated
 * from all of them. A sensor unusable in the passage has yy, mb, mm and its b row NAN. */
typedef struct sw_infl_sums {
  double nominal_kN;    /* the nominal axle loads' sum (kN) */
  double weighed_kN;    /* the passage's weighed train mass times g (kN; NAN: not weighed) — the row's
                           passage's, filled when read back */
  double temperature_c; /* the passage's girder temperature (°C; NAN: not measured), filled when read
                           back */
  double n_eff;         /* independent observations per sensor (after the nuisance) */
  double n_obs;         /* observations per sensor (after the nuisance) */
  size_t n_nodes;       /* K */
  double *node_m;       /* K */
  size_t n_sensors;     /* in the span model's order, ids in sensor */
  char (*sensor)[SW_ID_MAX];
  double *A;            /* K × K, symmetric, row-major */
  double *b;            /* n_sensors × K */
  double *yy, *mb, *mm; /* n_sensors */
} sw_infl_sums_t;

/* Allocates sums for K nodes and n_sensors sensors (zeroed); destroy takes NULL. */
sw_status_t sw_infl_sums_create(sw_ctx_t *ctx, size_t n_nodes, size_t n_sensors, sw_infl_sums_t **out);
void sw_infl_sums_destroy(sw_infl_sums_t *s);

/* What a passage record says, reduced to what assessment needs. */
typedef struct sw_passage_features {
  char passage[SW_ID_MAX];
  char bridge[SW_ID_MAX];
  unsigned span;
  char start_utc[32];
  long long start_s;
  char period[16];                /* monitoring period id (month, week or day) */
  char declared_train[SW_ID_MAX]; /* "" if the record did not say */
  double declared_speed_mps;      /* NAN if not given */
  char train[SW_ID_MAX];          /* identified from the axle pattern ("" if none matched) */
  double train_match;             /* share of the strain the train's signature leaves unexplained */
  bool train_disagrees;           /* declared and identified differ */
  double speed_mps;               /* identified from the signals */
  double speed_u_mps;             /* its standard uncertainty (NAN when not estimated) */
  char method[64];                /* how train, speed and axles were found ("signature", "axle pattern",
                                     "measured: ..." for an unknown train) */
  int direction;                  /* +1 up (towards the last span), -1 down */
  unsigned n_axles;
  double axle_m[SW_MAX_AXLES];              /* identified axle positions behind the first (m) */
  double axle_spacing_u_m[SW_MAX_AXLES];    /* a measured axle's spacing from the one before: its standard
                                               uncertainty (m; NAN: not estimated, and for the first) */
  unsigned n_vehicles;                      /* vehicles of the train (its cars, or of a measured layout); 0:
                                               no layout */
  unsigned char axle_bogie[SW_MAX_AXLES];   /* each axle's bogie, 0-based over the train */
  unsigned char axle_vehicle[SW_MAX_AXLES]; /* each axle's vehicle, 0-based */
  double axle_load_N[SW_MAX_AXLES];      /* each axle's static load weighed from the influence lines (N; NAN
                                            when not weighed) */
  double axle_load_u_N[SW_MAX_AXLES];    /* its standard uncertainty (N) */
  double train_mass_kg, train_mass_u_kg; /* the train's weighed mass and its standard uncertainty (NAN: not
                                            weighed) */
  double
      vehicle_mass_u_kg[SW_MAX_VEHICLES]; /* each vehicle's weighed mass's standard uncertainty (kg; its
                                             mass is the sum of its axles' loads over g; NAN: not weighed) */
  unsigned weigh_bogies_joined; /* axle pairs of one bogie whose loads the data could not tell apart (their
                                   difference regularised away) */
  double load_index; /* gross-load index: quasi-static strain area relative to the train's nominal */
  double t_enter_s, t_leave_s; /* first axle enters, last axle leaves the span */
  double f1_hz, damping_ratio; /* from the free vibration */
  double free_snr_db;
  bool free_weak; /* free vibration too weak to trust f1, damping and mode shape */
  double d_max_m; /* largest mid-span deflection over the passage from the strain history
                     (paper Eqs. 8-9, m, downward); NAN if too few sensors */
  size_t n_ref;   /* reference positions of the first axle (fractions of the span) */
  double ref_pos[SW_MAX_REF_POSITIONS];
  size_t n_sensors;
  sw_sensor_features_t *sensor; /* n_sensors */
  double *profile_ue;          /* n_ref × n_sensors: strain with the first axle at each reference position */
  double temperature_c;        /* the girder's measured temperature (°C), NAN when not measured */
  char temperature_source[16]; /* "header" (the record's temperature_c), "channels" (its temperature
                                  channels), "" */
  size_t n_aux;                /* channels of other kinds than strain */
  sw_aux_features_t *aux;
  size_t n_fatigue; /* the configured fatigue details of the span, counted (issue 20) */
  sw_fatigue_counts_t *fatigue;
  sw_infl_sums_t *infl; /* the influence-line sums of an identified train's passage (NULL: none); the
                           features own them. Not read back with the passage:
                           sw_archive_get_baseline_infl_sums */
} sw_passage_features_t;

/* Allocates features for n_sensors sensors and n_ref reference positions. */
sw_status_t sw_features_create(sw_ctx_t *ctx, size_t n_sensors, size_t n_ref, sw_passage_features_t **out);
void sw_features_destroy(sw_passage_features_t *f);
/* Gives f room for n fatigue details (zeroed; any before freed). */
sw_status_t sw_features_alloc_fatigue(sw_ctx_t *ctx, sw_passage_features_t *f, size_t n);
/* Vehicle v's weighed mass (kg): the sum of its axles' loads over g; NAN when it has no
 * axle or one is not weighed. */
double sw_features_vehicle_mass_kg(const sw_passage_features_t *f, unsigned v);

/* Allocates a record with room for the channels and samples (zeroed). */
sw_status_t sw_record_create(sw_ctx_t *ctx, size_t n_channels, size_t n_samples, sw_record_t **out);
void sw_record_destroy(sw_record_t *r);

/* A new record *out of the samples [begin, end) of r: its header and channels, its
 * start_utc advanced by begin samples (rounded down to the whole second: at an
 * integer rate, begin a multiple of it, exact) and its passage id passage. */
sw_status_t sw_record_slice(sw_ctx_t *ctx, const sw_record_t *r, size_t begin, size_t end,
                            const char *passage, sw_record_t **out);

/* (Files written atomically: sw_file_tmp_* of sw_core.h.) */

/* Writes a record in the "strainwatch-record 1" CSV dialect: '#' header lines,
 * then "time_s,ID,..." and one line per sample, strain to 0.001 µε. */
sw_status_t sw_record_write_csv(sw_ctx_t *ctx, const sw_record_t *r, const char *path);

/* ---- HDF5 records ----
 * Layout (documented in the README): the file holds a group /passages with one
 * group per passage, named by the passage id; each has a dataset "strain_ue"
 * (float64, channels × samples), a dataset "channels" (sensor ids, variable-length
 * strings, one per row of strain_ue) and attributes format = "strainwatch-record 1",
 * bridge, span, passage, start_utc, sample_rate_hz, unit = "microstrain" and,
 * optionally, train and speed_mps.
 *
 * Types as written: string attributes and channel ids are scalar / 1-D variable-length
 * UTF-8 strings; span is a scalar uint32; sample_rate_hz and speed_mps scalar float64;
 * strain_ue is contiguous IEEE float64 little-endian. The reader also accepts what
 * other tools write for the same content: fixed-length strings, any integer type for
 * span, any floating-point type for the numbers and strain (converted exactly to
 * double), 1-element arrays for scalars, chunked and compressed datasets (with the
 * filters libhdf5 has). It refuses data kept outside the file (external storage,
 * virtual datasets) and members reached through soft or external links. Other
 * attributes and datasets in a group are ignored. Groups are read in byte order of
 * their names (chronological for passage ids); the passage attribute, not the group
 * name, is the record's passage id.
 * Indices in messages count from 0, as h5dump and h5py show them.
 *
 * The HDF5 library prints its error stack to stderr unless told not to, and that
 * setting is library state: these functions never change it, they turn every failed
 * call into a status with a message. The CLI calls H5Eset_auto2(H5E_DEFAULT, NULL,
 * NULL) once at start-up -- and, since Debian's libhdf5 is the thread-safe build where
 * each thread has its own error stack, once more at the start of every thread that
 * reads or writes HDF5. */

/* Limits of one passage record, checked before anything is allocated (a damaged or
 * hostile header must not make the reader allocate gigabytes). A record of the
 * preset is 32 channels × 16000 samples (40 s at 400 Hz). */
#define SW_HDF5_MAX_CHANNELS 1024u                /* sensors on one span */
#define SW_HDF5_MAX_SAMPLES (1u << 24)            /* per channel: 11.6 h at 400 Hz */
#define SW_HDF5_MAX_VALUES ((size_t)1 << 26)      /* channels × samples: 512 MiB of float64 */
#define SW_HDF5_MAX_CHUNK_BYTES ((size_t)1 << 26) /* one chunk of a chunked dataset: 64 MiB */
#define SW_HDF5_RATE_MIN_HZ 1.0                   /* the range of records.rate_hz */
#define SW_HDF5_RATE_MAX_HZ 100000.0
#define SW_HDF5_SPEED_MAX_MPS 200.0 /* 720 km/h: above any train on rails */

/* Writes the records into a new HDF5 file at path (atomically: temporary name,
 * then rename; an existing file is replaced only on success). Every record is
 * checked first against the limits and rules the reader applies (ids non-empty and
 * short enough, unique channel ids, finite samples, rate and speed in range), and so
 * are the passage ids, which name the groups: unique within the file, no '/'.
 * Same records, same bytes (no timestamps are stored). SW_EDATA for a bad record,
 * SW_ECANTCREAT if the file cannot be created, SW_EIO if writing fails. */
sw_status_t sw_record_write_hdf5(sw_ctx_t *ctx, const sw_record_t *const *records, size_t n,
                                 const char *path);

/* Called for each passage group of an HDF5 file: st is SW_OK and r the record, or
 * st is the error (SW_EDATA ...) with ctx-style message in reason and r NULL. The
 * record is borrowed for the call. Returning non-OK stops the reading. */
typedef sw_status_t (*sw_record_sink_t)(void *user, const char *source, const char *group,
                                        const sw_record_t *r, sw_status_t st, const char *reason);

/* Reads every passage of an HDF5 file. A broken group is reported to fn and the
 * others still read; a file that is not HDF5 or has no /passages is an error of
 * the call (SW_EDATA, message naming the file). group is the name of the link
 * below /passages; reason reads "FILE: group /passages/NAME: attribute span has type
 * string, expected an integer". Returns SW_OK when every group was offered to fn
 * (broken or not), SW_ENOINPUT if the file cannot be opened, SW_ENOMEM, or the
 * status fn returned to stop. */
sw_status_t sw_record_read_hdf5(sw_ctx_t *ctx, const char *path, sw_record_sink_t fn, void *user);

/* Whether the file starts with the HDF5 signature (at offset 0 or, after a user
 * block, at 512, 1024, 2048, ... bytes, where the HDF5 library looks for it). False
 * for a file that cannot be read. */
bool sw_is_hdf5_file(const char *path);

/* sw_record_read_hdf5 in a child process with a memory and a time limit, the
 * passages streamed back to fn in this process: libhdf5 can crash or exhaust memory
 * on a damaged file before the reader can check it, and this way the caller goes on.
 * A crash, a limit or a stop of the child is SW_EDATA naming the file and how many
 * passages came before (those were given to fn); *n_passages counts them. */
sw_status_t sw_record_read_hdf5_isolated(sw_ctx_t *ctx, const char *path, sw_record_sink_t fn, void *user,
                                         size_t *n_passages);
/* The same for many files: one reader process serves them in turn (a fork per file
 * of a large process costs more than the reading), a new one started after one is
 * lost. Not for concurrent use. */
typedef struct sw_hdf5_reader sw_hdf5_reader_t;
sw_status_t sw_hdf5_reader_create(sw_ctx_t *ctx, sw_hdf5_reader_t **out);
sw_status_t sw_hdf5_reader_read(sw_ctx_t *ctx, sw_hdf5_reader_t *h, const char *path, sw_record_sink_t fn,
                                void *user, size_t *n_passages);
void sw_hdf5_reader_destroy(sw_hdf5_reader_t *h);

/* ---- MATLAB records: reading (sw_mat_layout_t is above, with the dialects) ---- */

/* Whether the file starts with a MAT file's 128-byte header: the text "MATLAB 5.0
 * MAT-file" (v5) or "MATLAB 7.3 MAT-file" (v7.3, as MATLAB and libmatio write it) and
 * the byte-order mark "IM" or "MI" at its end. False for a file that cannot be read. */
bool sw_is_mat_file(const char *path);

/* Reads one MAT file into a raw record *out: the channels named by the file's labels
 * (kind strain, values as stored, no unit conversion), rate_hz from the layout,
 * start_utc from its start ("" when the layout names none), bridge, passage and train
 * empty, span 0, speed and temperature NAN. Every limit of a CSV record
 * (SW_RECORD_MAX_*) is checked from the variables' sizes before their data is read.
 * libmatio reads a top-level variable whole, so every field and cell of each one named
 * (a struct's other fields too) is checked from its description first: numbers, text,
 * structs and cells only (no sparse matrices, objects, function handles), nested at
 * most 8 deep, and at most 640 MiB together. Data of any real numeric class is
 * converted to double; NaN and Inf samples are refused. Labels are non-empty, unique,
 * printable and shorter than SW_ID_MAX bytes (16-bit characters become UTF-8). A time
 * vector gives the rate from its mean step, every step within 10 % of it; a start is
 * an ISO 8601 string (UTC unless it names a zone) or a datenum, to the second.
 * Messages count from 1, as MATLAB does: "rec.data: (3,2)", "rec.labels: cell {2}".
 * A damaged, truncated or mistyped file is SW_EDATA with "FILE: variable rec.data: what
 * it is, what was expected"; SW_ENOINPUT if it cannot be opened; SW_EUSAGE for a
 * layout that names no labels or data, both a rate and a time, or neither and no
 * declared rate. libmatio's own messages are dropped (a log function set once per
 * process); libhdf5's printing of v7.3 errors is the CLI's, as for sw_record_read_hdf5. */
sw_status_t sw_record_read_mat(sw_ctx_t *ctx, const char *path, const sw_mat_layout_t *layout,
                               sw_record_t **out);

/* sw_record_read_mat in the reader process of sw_hdf5_reader_t (v7.3 files are read
 * by libhdf5, which can crash or exhaust memory on a damaged file): the raw record
 * comes back in *out, a crash or limit of the child is SW_EDATA naming the file. */
sw_status_t sw_hdf5_reader_read_mat(sw_ctx_t *ctx, sw_hdf5_reader_t *h, const char *path,
                                    const sw_mat_layout_t *layout, sw_record_t **out);

/* ---- the archive (SQLite, WAL) ---- */

typedef struct sw_archive sw_archive_t;

/* Current schema version; sw_archive_open migrates older archives up to it. */
#define SW_ARCHIVE_SCHEMA_VERSION 11

/* Opens or creates the archive at path (WAL journal, foreign keys, busy timeout),
 * applying the schema migrations it lacks, each in its own transaction. Errors:
 * SW_ECANTCREAT (cannot create), SW_EIO (not an archive, corrupt, locked too long),
 * SW_EDATA (made by a newer strainwatch). Caller closes with sw_archive_close. */
sw_status_t sw_archive_open(sw_ctx_t *ctx, const char *path, sw_archive_t **out);
void sw_archive_close(sw_archive_t *a);
int sw_archive_schema_version(const sw_archive_t *a);

/* Whether a file of this content (SHA-256, hex) was ingested before, as a passage
 * (*passage gets its id) or as a rejection (*passage gets ""). */
sw_status_t sw_archive_find_hash(sw_ctx_t *ctx, sw_archive_t *a, const char *sha256_hex, bool *known,
                                 char *passage, size_t n);

/* Stores one passage — features, faulty sensors, reference profiles, its axles
 * (position, bogie, vehicle, measured load), its auxiliary channels, its period,
 * the source path and content hash — in one transaction: all or nothing. An
 * auxiliary channel must be of another kind than strain. A passage
 * (bridge, span, passage id) already archived from other content is SW_EDATA. */
sw_status_t sw_archive_put_passage(sw_ctx_t *ctx, sw_archive_t *a, const sw_passage_features_t *f,
                                   const char *source_path, const char *sha256_hex);

/* Stores a rejected file with its reason, in one transaction. */
sw_status_t sw_archive_put_rejection(sw_ctx_t *ctx, sw_archive_t *a, const char *source_path,
                                     const char *sha256_hex, const char *reason);
/* The same with the span (0: unknown) and period (NULL: unknown) of the rejected
 * record, when its header could be read. */
sw_status_t sw_archive_put_rejection_at(sw_ctx_t *ctx, sw_archive_t *a, const char *source_path,
                                        const char *sha256_hex, const char *reason, unsigned span,
                                        const char *period);
/* The rejected records of a span and period (those whose header named them): their
 * paths and reasons, *paths and *reasons of *n (freed with sw_archive_free_strings),
 * oldest first. */
sw_status_t sw_archive_get_rejections(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *period,
                                      char ***paths, char ***reasons, size_t *n);
/* Rejected records of a span and period (those whose header named them). */
sw_status_t sw_archive_count_rejections(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *period,
                                        long long *n);

/* Passages of a span (0: every span) and period (NULL: every period), ordered by
 * start time then passage id. *out is an array of *n features (NULL if none), freed
 * with sw_archive_free_passages. Read in one transaction: a consistent snapshot. */
sw_status_t sw_archive_get_passages(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *period,
                                    sw_passage_features_t ***out, size_t *n);
/* The passages of a span's baseline: one period, or the ranges and lists of periods
 * of sw_baseline_parse (SW_EUSAGE for an id that is neither), in time order. */
sw_status_t sw_archive_get_baseline_passages(sw_ctx_t *ctx, sw_archive_t *a, unsigned span,
                                             const char *baseline, sw_passage_features_t ***out, size_t *n);
void sw_archive_free_passages(sw_passage_features_t **p, size_t n);
/* The influence-line sums of the passages of a span's baseline (as
 * sw_archive_get_baseline_passages; passages without sums left out), in time order,
 * each with its passage's weighed mass: *out of *n, freed with sw_archive_free_infl_sums. */
sw_status_t sw_archive_get_baseline_infl_sums(sw_ctx_t *ctx, sw_archive_t *a, unsigned span,
                                              const char *baseline, sw_infl_sums_t ***out, size_t *n);
void sw_archive_free_infl_sums(sw_infl_sums_t **s, size_t n);
/* The passages whose id is passage, of every bridge and span (a passage recorded on
 * several spans has a row for each), in the order of sw_archive_get_passages; *n 0
 * when there is none. Freed with sw_archive_free_passages. */
sw_status_t sw_archive_find_passages(sw_ctx_t *ctx, sw_archive_t *a, const char *passage,
                                     sw_passage_features_t ***out, size_t *n);

/* A detail's fatigue counts summed over passages (sw_archive_fatigue_sum). */
typedef struct sw_fatigue_sum {
  size_t passages;            /* passages of the span that list the detail */
  size_t counted;             /* ... and whose stress could be counted */
  sw_fatigue_counts_t counts; /* their histograms added (path empty) */
} sw_fatigue_sum_t;

/* The fatigue counts of detail over the passages of span in period, or with
 * cumulative over every period that starts no later than period: a sum in the
 * archive, never a re-read of records. One read transaction. */
sw_status_t sw_archive_fatigue_sum(sw_ctx_t *ctx, sw_archive_t *a, unsigned span, const char *detail,
                                   const char *period, bool cumulative, sw_fatigue_sum_t *out);

/* A monitoring period present in the archive. */
typedef struct sw_period_info {
  char id[16];
  unsigned span;
  long long passages;
  long long first_start_s, last_start_s;
} sw_period_info_t;

/* Periods with their passage counts per span, ordered by span then period (by start
 * time). *out is an array of *n (NULL if none), freed with free(). */
sw_status_t sw_archive_list_periods(sw_ctx_t *ctx, sw_archive_t *a, sw_period_info_t **out, size_t *n);

/* Rows of a table (passages, rejections, sensor_features, ...), for reports and tests. */
sw_status_t sw_archive_count(sw_ctx_t *ctx, sw_archive_t *a, const char *table, long long *n);

/* SHA-256 of a buffer as 64 hex digits plus NUL. */
void sw_sha256_hex(const void *data, size_t n, char out[65]);

/* Additions to the archive contract (archive.c). */

/* How long a call waits for another process's write lock before failing with
 * "archive is locked by another strainwatch process" (SW_EIO). */
#define SW_ARCHIVE_BUSY_TIMEOUT_MS 10000

/* Sets the lock wait of this connection (ms, >= 0); sw_archive_open sets
 * SW_ARCHIVE_BUSY_TIMEOUT_MS. */
void sw_archive_set_busy_timeout(sw_archive_t *a, int ms);

/* An enclosing write transaction, e.g. for all passages of one HDF5 file so that a
 * killed ingest leaves none of them and the rerun (which finds the hash unknown)
 * stores them all. Inside it each put is a savepoint: a failed put undoes only
 * itself. sw_archive_close rolls back a transaction left open. */
sw_status_t sw_archive_begin(sw_ctx_t *ctx, sw_archive_t *a);
sw_status_t sw_archive_commit(sw_ctx_t *ctx, sw_archive_t *a);
void sw_archive_rollback(sw_archive_t *a);

/* SHA-256 of a file's content, streamed (64 hex digits plus NUL). SW_ENOINPUT if the
 * file cannot be opened, SW_EIO on a read error; the message names the file. */
sw_status_t sw_sha256_file(sw_ctx_t *ctx, const char *path, char out[65]);

/* Appends x with exactly `decimals` decimals (rounded half away from zero) to buf,
 * returning the new end. Deterministic and much faster than printf. |x| < 9e15. */
char *sw_format_fixed(char *buf, double x, int decimals);

/* ---- baselines, calibrations and assessments ---- */

/* Marks period as the healthy baseline of a span (baseline id = the period id):
 * the baselines row with its passage count, f1 and damping (NAN: not measured) and
 * the baseline_periods row, replacing an earlier marking of the same id. */
sw_status_t sw_archive_put_baseline(sw_ctx_t *ctx, sw_archive_t *a, const char *period, const char *bridge,
                                    unsigned span, long long passages, double f1_hz, double damping_ratio,
                                    const char *note);

/* Stores a calibration of a span against a marked baseline: the method name, its
 * parameters and curves as JSON text, and the objective (a residual; NAN if none).
 * Calibrations accumulate; the latest counts. */
sw_status_t sw_archive_put_calibration(sw_ctx_t *ctx, sw_archive_t *a, const char *baseline,
                                       const char *bridge, unsigned span, const char *method,
                                       const char *parameters_json, double objective);

/* The latest calibration of a span: against baseline (NULL: any baseline). *found
 * false if there is none; otherwise *baseline_out (the baseline id, of
 * baseline_len bytes) and *parameters_json (malloc'd, caller frees) are set. */
sw_status_t sw_archive_get_calibration(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                       const char *baseline, bool *found, char *baseline_out,
                                       size_t baseline_len, char **parameters_json);

/* Stores the assessment of a span for a period against a baseline (the span's
 * assessment JSON), replacing an earlier one of the same four keys. */
sw_status_t sw_archive_put_assessment(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                      const char *period, const char *baseline, long long passages_used,
                                      long long passages_rejected, const char *condition,
                                      const char *result_json);

/* Where passage (bridge, span, passage id) came from: its source path ("FILE" or, for
 * HDF5, as stored). *found false if the archive has no such passage. */
sw_status_t sw_archive_passage_source(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                      const char *passage, bool *found, char *path, size_t path_len);

/* The stored assessments of a span against baseline for the periods up to and
 * including up_to (ordered by the periods' start): *periods and *results are arrays
 * of *n malloc'd strings, freed with sw_archive_free_strings. */
sw_status_t sw_archive_get_assessments(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                       const char *baseline, const char *up_to, char ***periods,
                                       char ***results, size_t *n);
void sw_archive_free_strings(char **s, size_t n);

/* The latest stored assessment of every span of bridge (of its latest period; of
 * those, the latest written), by span: *spans (malloc'd), *periods, *baselines,
 * *results (freed with sw_archive_free_strings) of *n. */
sw_status_t sw_archive_latest_assessments(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge,
                                          unsigned **spans, char ***periods, char ***baselines,
                                          char ***results, size_t *n);

/* A span's period whose report is due: passages up to last_passage_id are in it. */
typedef struct sw_report_due {
  char bridge[SW_ID_MAX];
  unsigned span;
  char period[16];
  long long last_passage_id;
} sw_report_due_t;

/* The span periods holding a passage newer than their last recorded report, by
 * bridge, span and period start; *out (malloc'd, caller frees) of *n. */
sw_status_t sw_archive_stale_reports(sw_ctx_t *ctx, sw_archive_t *a, sw_report_due_t **out, size_t *n);
/* Records that the report of d is written (up to its last_passage_id). */
sw_status_t sw_archive_put_report(sw_ctx_t *ctx, sw_archive_t *a, const sw_report_due_t *d);

/* ---- notifications: what run told about (issue 24) ---- */

/* The condition of the span's latest stored assessment of a period before period
 * (by the periods' start; of several, the latest written): *found false when there
 * is none, else its period and condition ("good", "watch", "alert"). */
sw_status_t sw_archive_previous_condition(sw_ctx_t *ctx, sw_archive_t *a, const char *bridge, unsigned span,
                                          const char *period, bool *found, char *period_out,
                                          size_t period_len, char *condition, size_t condition_len);

/* One event told about: kind "condition" or "gauge"; sensor, conditions, reasons
 * NULL or ""; command and mail what they came to ("exit 0", "not found", "timed
 * out after 60 s", "" when not configured). */
typedef struct sw_notification {
  const char *kind, *bridge;
  unsigned span;
  const char *period, *sensor, *old_condition, *new_condition, *reasons, *command, *mail;
} sw_notification_t;

/* Whether an event of kind about (bridge, span, period, sensor; sensor NULL: "") was
 * told about; *found, and the new condition of the latest such in new_condition. */
sw_status_t sw_archive_notified(sw_ctx_t *ctx, sw_archive_t *a, const char *kind, const char *bridge,
                                unsigned span, const char *period, const char *sensor, bool *found,
                                char *new_condition, size_t n);
/* Records a notification (the time: SOURCE_DATE_EPOCH, else now). */
sw_status_t sw_archive_put_notification(sw_ctx_t *ctx, sw_archive_t *a, const sw_notification_t *r);

/* The largest rejection id in *last_id; with after_id >= 0 also the rejections
 * after it up to that one, in the order stored: *paths and *reasons of *n, freed
 * with sw_archive_free_strings (what an ingest just rejected). */
sw_status_t sw_archive_rejections_after(sw_ctx_t *ctx, sw_archive_t *a, long long after_id,
                                        long long *last_id, char ***paths, char ***reasons, size_t *n);

#endif
