strainwatch(1)

# NAME

strainwatch - condition assessment of high-speed railway bridges from train-induced strain

# SYNOPSIS

*strainwatch* [*-q*|*-v*] [*--progress*=*auto*|*always*|*never*] _COMMAND_ [_options_]

*strainwatch* *--help* | *--version*

# DESCRIPTION

*strainwatch* tells a railway's bridge maintenance department which spans of a
high-speed line are losing stiffness, where, and by how much, from the strain that
ordinary passing trains induce in the girders. It follows Li, Li, Lv and Li (2015),
"Condition assessment for high-speed railway bridges based on train-induced strain
response" (Structural Engineering and Mechanics 54(2)), and adds what practice needs:
noise, thermal drift of the gauges, varying speeds and passenger loads.

For each instrumented span the bridge is described in a YAML configuration (box
section as layered plates, spans and bearings, strain sensors on the soffit, the
traffic). The monitoring system delivers one strain record per train passage and
span. *strainwatch* checks every record, reduces each passage to its features (the
identified train, speed and load, first natural frequency and damping of the free
vibration after the train, quasi-static strain and strain area at every sensor) and
keeps them in a SQLite archive per bridge or per span. A healthy monitoring period is
marked as the _baseline_: the finite-element model of the span is updated to it
(effective stiffness and mass per metre) and calibrated with degradation zones of
known degree alpha, which gives the strain-mode index beta(alpha) of the paper
(Eq. 10) at every sensor. Every later period (a calendar month by default, or a week
or a day) is then assessed against the baseline: the change of the first frequency
and its significance, the mid-span deflection from strain, the design-code checks
(frequency and deflection limits), the sensors where the strain grew beyond its
scatter once load and speed are removed, and at each of them the degree alpha of
the loss of bottom-flange stiffness (in percent) with a 95 % interval. Each span
gets a condition, *good*, *watch* or *alert*, with its reasons, and a paged
condition report (PDF and PNG, English or Chinese) with its figures.

Without *-c* every command works on the built-in preset *yang-zhuang*: the three
simply supported 32 m prestressed-concrete box girders of the Yang Zhuang bridge on
the Beijing-Shanghai line, with 32 sensors on span 2.

Results meant for programs (paths written, JSON, counts) go to standard output;
messages, warnings and progress go to standard error.

Monitoring periods are named by an _ID_: a month *2026-11*, an ISO week *2026-W45*
or a day *2026-11-03*, matching the configuration's *assessment.period*.

# OPTIONS

Global options stand before the command.

*-q*, *--quiet*
	Print only errors on standard error: no warnings, notes or progress.

*-v*, *--verbose*
	Print more detail of the work on standard error.

*--progress*=*auto*|*always*|*never*
	Progress lines of *simulate*, *calibrate* and *run* on standard error: *auto* (the
	default) on a terminal only, *always* also when standard error is a file or
	pipe, *never* not at all.

*-h*, *--help*
	Print the commands with their options and the exit codes, and exit.

*--version*
	Print "strainwatch _VERSION_" and exit.

# COMMANDS

Every command also takes *-h*, *--help*, which prints its usage and exits 0.
A long option's value may follow as the next word or after "=" (*--period=2026-11*).
_CONFIG_ is a bridge configuration in YAML; without *-c* the built-in preset is
used (see *config show*).

## demo

*strainwatch demo* [*-o* _DIR_]

The whole pipeline on the built-in bridge, nothing else needed: simulates a healthy
month (2026-09) and a later month (2026-11) with degradation on span 2 (30 % over
1 m at 16.3 m, near the mid-span sensor S17, and 15 % at 4.3 m), 30 passages each,
ingests them, calibrates on the healthy month, assesses and reports both months and
prints where the reports are. Takes about half a minute.

*-o*, *--output* _DIR_
	The folder to write into (default *./strainwatch-demo*): _DIR_/records/,
	_DIR_/archive.db and _DIR_/reports/. A folder holding an earlier demo's archive is
	refused.

## modes

*strainwatch modes* [*-c* _CONFIG_] [*--json*]

The bridge model of every span: natural frequencies (Hz), mode shapes and strain
mode shapes at the sensors, and the section properties (bending stiffness EI in
N·m², mass per metre in kg/m, distance of the bottom fibre from the neutral axis
in m).

*-c*, *--config* _CONFIG_
	The bridge configuration.

*--json*
	Write the same as JSON on standard output (span, span_m, frequencies_hz,
	EI_Nm2, mass_kg_m, bottom_fibre_m, ...).

## simulate

*strainwatch simulate* [*-c* _CONFIG_] *-o* _DIR_ [*--period* _ID_] [*--passages* _N_]
\[*--seed* _S_] [*--train* _NAME_] [*--speed* _MPS_] [*--load* _CLASS_] [*--damage* _SPEC_]...
\[*--noise* _SIGMA_UE_] [*--irregularity* _SPECTRUM_|*none*] [*--drift* _UE_]
\[*--offset* _UE_] [*--truth*] [*--format* *csv*|*hdf5*] [*--temperature* _C_]
\[*--environment* *config*|*none*] [*--sensor-fault* _SPEC_]... [*--jobs* _N_]

Runs trains over the bridge (a train-track-bridge model with track irregularity)
and writes what a monitoring system would deliver: one record per passage and
instrumented span, triggered as the train approaches, with sensor offsets, a slow
thermal drift and white noise added. Prints the paths written, one per line. Values
not given come from the configuration's *traffic*, *records* and *noise* sections;
each disturbance is switched off by 0 (or *none*).

*-c*, *--config* _CONFIG_
	The bridge configuration.

*-o*, *--output* _DIR_
	The folder the records are written into (created if missing). Required.

*--period* _ID_
	The monitoring period over which the passages are spread (month, week or day).
	Default: the month of *SOURCE_DATE_EPOCH* when set, else the current month.

*--passages* _N_
	The number of passages, 1 to 100000 (default 30).

*--seed* _S_
	The seed of the random choices (trains, speeds, loads, noise), a whole number
	>= 0 (default 1). The same seed gives the same records.

*--train* _NAME_
	Every passage by this train of the library (built in: *CRH2*, *CRH380A*, the
	EN 1991-2 *HSLM-A1* ... *HSLM-A10*, and the trains of the configuration).
	Default: the configuration's traffic mix.

*--speed* _MPS_
	Every passage at this speed in m/s (above 0, at most 150). Default: uniform
	in the configuration's band traffic.speed_min_mps to speed_max_mps (72 to 83
	m/s in the preset).

*--load* *empty*|*partial*|*normal*|*full*
	Every passage with this passenger load class. Default: the configuration's
	mix of loads.

*--damage* span=_S_,x=_X_,length=_L_,alpha=_A_
	Reduce the bottom-flange modulus of span _S_ by the fraction _A_ (0.30 is
	30 %) over _L_ m centred _X_ m from the span's fixed bearing. May be given up
	to 64 times; adds to the configuration's *damage* list.

*--noise* _SIGMA_UE_
	The standard deviation of the white measurement noise in microstrain (µε),
	>= 0 (default: records.noise_ue of the configuration, 0.5 µε).

*--irregularity* *tbt3352*|*german-low*|*german-high*|*none*
	The spectrum of the track irregularity (TB/T 3352, German low or high
	disturbance), or *none* for a perfect track (default: irregularity.spectrum,
	*tbt3352*).

*--drift* _UE_
	The size of the slow thermal drift in microstrain, >= 0 (default:
	records.drift_ue, 2 µε).

*--offset* _UE_
	The standard deviation of the sensors' zero offsets in microstrain, >= 0
	(default: records.offset_ue, 5 µε).

*--truth*
	Also write, per passage, a _NAME_.truth.csv file with the clean strain at every
	sensor (µε), the mid-span deflection (mm) and acceleration (m/s²) of every span
	and the position of the first axle (m); *ingest* recognises and skips it. With
	seasons (below) its header also has the true *air_c*, *girder_c*, *E_factor*
	and *end_restraint* of the passage.

*--format* *csv*|*hdf5*
	The records in the *strainwatch-record 1* CSV dialect (the default) or as
	HDF5, one file per record.

*--temperature* _C_
	Pin the girder's temperature at _C_ °C (-80 to 100) for every passage: the
	model's modulus and end restraint are those of that temperature (from the
	configuration's *environment* coefficients) and the records carry it as
	*temperature_c*, also when the environment is switched off.

*--environment* *config*|*none*
	Seasons in the simulated world as the configuration's *environment* says
	(*config*, the default: when *environment.enabled* is true every passage is
	simulated at the air and girder temperature of its time stamp, the records
	carry the measured girder temperature and the span's temperature sensors
	become channels), or *none*: no seasons even if the configuration enables
	them.

*--sensor-fault* _SENSOR_:_KEY_=_VALUE_[,_KEY_=_VALUE_...], *--sensor-fault* _SENSOR_:*dead*[,from=_PERIOD_]
	A fault of strain gauge _SENSOR_ in its records, as a logger would deliver
	it; the truth's clean strain stays the true strain. Keys: *gain*=_F_ (the
	strain the gauge reports times _F_ > 0: 1.25 is 25 % more; not its zero
	offset, the thermal drift or the noise), *offset*=_UE_ (µε added to every
	sample), *drift*=_UE_ (µε a month: the offset walks that much per mean
	Gregorian month, 30.44 days, from the start of *from*'s period, else of
	*--period*'s; constant within a passage), *noise*=_F_ (the noise's standard
	deviation times _F_ >= 0), and *from*=_PERIOD_ (only passages that start at
	or after that period's start; default: all). *dead*: the channel reads one
	value, its zero offset, throughout (flat, which *ingest* screens out as
	faulty; the passage is still ingested). Values at most 1e6 in size. May be
	given up to 64 times; several faults of one gauge compose (gains and noise
	factors multiply, offsets add). With *--truth* each fault that applies to a
	passage is a header line *# sensor_fault:* of its truth file. The other
	gauges' records are the same bytes as without the option.

*--jobs* _N_
	Worker threads, 1 to 256 (default: the machine's cores).

## ingest

*strainwatch ingest* [*-c* _CONFIG_] *-a* _ARCHIVE_ [*--jobs* _N_] _PATH_...

Reads every record at each _PATH_ (a file, or a folder searched recursively: CSV
records of the configured dialects, bare exports with their columns by position,
HDF5 files, and MATLAB files of a dialect with *format: matlab*, MAT v5 and v7.3;
strain gauge bridges recorded in mV/V or V/V become strain through the bridge the
dialect names), checks it, extracts the
passage's features and stores them in the archive, one transaction per passage. A
record already in the archive (by its content, even renamed) is skipped. A bad
record is named on standard error with the reason (file, line and column where
there is one), kept in the archive's *rejections* table, and the others still go
in; the exit status is then 1. A sensor that is flat, clipped or dropping out is
marked faulty for that passage and left out. Prints
"ingested=_N_ duplicates=_N_ rejected=_N_ skipped=_N_".

*-c*, *--config* _CONFIG_
	The bridge configuration (sensor ids, record dialects).

*-a*, *--archive* _ARCHIVE_
	The SQLite archive file, created if missing. Required.

*--jobs* _N_
	Worker threads, 1 to 64 (default: the machine's cores). The archive is the
	same for any number.

## calibrate

*strainwatch calibrate* [*-c* _CONFIG_] *-a* _ARCHIVE_ *--baseline* _ID_ [*--span* _N_] [*--jobs* _N_]

Marks the monitoring period _ID_ as the healthy baseline of every span with
passages in it and calibrates the span to it: the effective stiffness factor from
the quasi-static strain of the identified trains at their nominal loads, the mass
per metre (kg/m) from the baseline's median first frequency, then degradation zones
of degree alpha (*assessment.calibration* of the configuration: 5 to 50 % in steps
of 5, 1.0 m long) at every sensor of the updated model, giving the strain-mode
index beta(alpha) and the strain change(alpha) at each sensor, fitted by least
squares. The result is printed and stored in the archive; *assess*, *report* and
*run* use the latest calibration of each span.

*-c*, *--config* _CONFIG_
	The bridge configuration.

*-a*, *--archive* _ARCHIVE_
	The archive that holds the baseline's passages. Required.

*--baseline* _ID_
	The healthy monitoring period. Required.

*--span* _N_
	Only span number _N_ (counted from 1).

*--jobs* _N_
	Threads for the degraded models, 1 to 64 (default: the processors).

## assess

*strainwatch assess* [*-c* _CONFIG_] *-a* _ARCHIVE_ *--period* _ID_ [*--baseline* _ID_] [*-o* _FILE.json_]

Assesses every span for a monitoring period against its healthy baseline: the
first frequency (Hz) and damping ratio with their change and its significance
(z-score), the mid-span deflection from strain (mm), the design-code checks with
limit, value and margin, the degradation located sensor by sensor (matched
passages, load and speed removed) with its strain change (µε and %), the
strain-mode index beta with its standard uncertainty (from the first strain modes
of the period and of the baseline, each fitted to all their passages' free
vibrations), the degree alpha (%) with a 95 % interval from the strain change and,
when its interval is narrow enough (*assessment.beta_max_halfwidth_pct*), from beta,
each finding's class (*degradation*, *possible gauge fault* or *undecided*: what a
loss of that degree there must do to the first frequency, the strain mode and a gauge
at the same section, *assessment.fault_separation_z*, *assessment.redundant_within_m*;
a possible gauge fault grades watch, never alert),
and the condition *good*, *watch* or *alert* with its reasons (rules: the
configuration's *assessment* section), and the gauges' health: per strain gauge the
share of passages it was usable in, its zero level and that level's walk, its noise,
its sensitivity against the model and its neighbours, and whether it needs attention
(rules: the *health* section; *sensors[]* in the JSON). Writes the assessment JSON and stores each span's in the
archive.

*-c*, *--config* _CONFIG_
	The bridge configuration.

*-a*, *--archive* _ARCHIVE_
	The archive. Required.

*--period* _ID_
	The monitoring period to assess. Required.

*--baseline* _ID_
	Compare with this period instead of the baseline of the span's latest
	*calibrate*.

*-o*, *--output* _FILE.json_
	Write the JSON to this file (atomically) instead of standard output.

## report

*strainwatch report* [*-c* _CONFIG_] *-a* _ARCHIVE_ *--period* _ID_ *-o* _DIR_ [*--baseline* _ID_]
\[*--span* _N_] [*--dpi* _D_] [*--render-threads* _N_] [*--template* _FILE_ | *--lang* _LANG_]
\[*--page-dpi* _D_] [*--no-index*]

Assesses every span with passages in the period (as *assess* does, and stores it)
and writes into _DIR_/_bridge_/span-_n_/_ID_/: assessment.json, the figures (strain
history and spectrum of the period's median passage, deflection from strain,
peak-strain envelope, degradation map, strain mode shapes, calibration curves,
trends over the periods, f1 against temperature, the fatigue S-N diagram and damage
of the span's fatigue details, the period's train-mass histogram per train type, the
gauges' health) as PNG and vector PDF, the 3-D girder fig-9-girder.png,
and the paged condition report report.pdf (A4) with page-1.png ... of its pages. The
folder appears complete or not at all. Then the bridge's overview
_DIR_/_bridge_/index.json and index.pdf, the latest condition of every span in the
archive, and the static site of _DIR_ in the report's language: _DIR_/index.html (a
row per span found in _DIR_), _DIR_/_bridge_/index.html, span-_n_/index.html (with
trends.svg) and span-_n_/_ID_/index.html, HTML pages with relative links only,
rewritten only where their content changed.

*-c*, *--config* _CONFIG_
	The bridge configuration.

*-a*, *--archive* _ARCHIVE_
	The archive. Required.

*--period* _ID_
	The monitoring period to report. Required.

*-o*, *--output* _DIR_
	The reports folder. Required.

*--baseline* _ID_
	Compare with this period instead of the span's calibrated baseline.

*--span* _N_
	Only span number _N_.

*--dpi* _D_
	Resolution of the PNG charts in dots per inch, 50 to 600 (default 150, which
	gives 1600x1000 pixels).

*--render-threads* _N_
	llvmpipe threads of the OSMesa 3-D rendering, 0 to 32 (default 1).

*--template* _FILE_
	Lay the condition report out from this template file instead of a built-in
	one (format: templates/README.md in the source). Not with *--lang*.

*--lang* _LANG_
	The report's language, whatever the locale: *en* (the default), *zh-CN*
	(Chinese, with its own template), or any language with a catalogue
	(po/_LANG_.po in the source, installed as
	/usr/share/locale/_LANG_/LC_MESSAGES/strainwatch.mo): the figures', tables',
	code names' and reasons' words from it, on the English template. A language
	without a catalogue exits 64.

*--page-dpi* _D_
	Resolution of the page PNGs in dots per inch, 30 to 600 (default 100).

*--no-index*
	Do not write the bridge's overview (a line run with an archive per span builds
	the overviews with *index*).

## run

*strainwatch run* [*-c* _CONFIG_] *-a* _ARCHIVE_ *--inbox* _DIR_ *-o* _DIR_ [*--jobs* _N_] [*--summary* _FILE_] [*--lang* _LANG_]

*strainwatch run* *--line* _LINE_ *-a* _ARCHIVE_DIR_ *--inbox* _DIR_ *-o* _DIR_ [*--shard* _I_/_N_] [*--jobs* _N_] [*--summary* _FILE_] [*--lang* _LANG_]

The nightly job: ingests the records in the inbox that the archive does not have
yet (by content), calibrates spans whose configured *assessment.baseline* period
is over, then assesses and reports every span period that received passages since
its last report, into _DIR_ as *report* does. Spans without a calibrated baseline are
named and left due. Prints the paths written on standard output and a summary line
on standard error; a second run with nothing new writes nothing, and a run killed at
any point is completed by the next. Only one *run* works on an archive at a time
(exit 75 for the other).

The configuration's *notify* section runs a command (without a shell, the event in
*SW_\** environment variables) and sends mail through sendmail when a span's
condition changes or a gauge needs attention, once per change (the archive keeps
what was told); a failure of either is logged and does not change the exit code. The
night's summary (JSON: what was ingested, rejected, assessed, changed and notified,
and the errors) is written to _DIR_/run-summary.json.

*-c*, *--config* _CONFIG_
	The bridge configuration (not with *--line*).

*-a*, *--archive* _ARCHIVE_ | _ARCHIVE_DIR_
	The archive file; with *--line* the folder of the span archives
	_ARCHIVE_DIR_/_bridge_/span-_n_.sqlite. Required.

*--inbox* _DIR_
	The folder where the monitoring system delivers the records. Required.

*-o*, *--output* _DIR_
	The reports folder. Required.

*-l*, *--line* _LINE_
	Run a whole railway line: _LINE_ is a YAML file listing each bridge's
	configuration (relative to it) and its inbox subfolder. Every span has its own
	archive, is calibrated against the configuration's *assessment.baseline* once a
	later period has passages, and is reported; then the overviews _DIR_/_bridge_/index.\*
	and _DIR_/index.\* are built.

*--shard* _I_/_N_
	With *--line*: only the _I_-th of _N_ shares of the spans (round robin in line
	order, 1 <= _I_ <= _N_ <= 100000), without the overviews (run *index* after all
	shards). Inside a Slurm array job the share comes from *SLURM_ARRAY_TASK_ID*
	and *SLURM_ARRAY_TASK_COUNT* (or *SLURM_ARRAY_TASK_MIN* and *SLURM_ARRAY_TASK_MAX*) when
	*--shard* is not given.

*--jobs* _N_
	Threads for ingest, calibration and rendering, 1 to 64 (default:
	*SLURM_CPUS_PER_TASK* in a Slurm job, 1 in a shard, else the machine's cores).

*--summary* _FILE_
	The night's summary goes to _FILE_ instead of _DIR_/run-summary.json (a
	shard's: _DIR_/run-summary-_I_-of-_N_.json).

*--lang* _LANG_
	The reports' and the overviews' site's language, as *report --lang*.

## index

*strainwatch index* *-l* _LINE_ *-a* _ARCHIVE_DIR_ *-o* _DIR_ [*--lang* _LANG_]

Builds the overviews of a line: _DIR_/_bridge_/index.json and index.pdf for every
bridge and _DIR_/index.json and index.pdf for the whole line, from the latest
assessment of every span in its archive (a span with none yet is listed as not
assessed), and the static site of _DIR_ (as *report* writes it, in *--lang*'s language, the
line's spans without a report listed as not assessed). The final step of a line run
split into shards (a Slurm array: submit it with --dependency=afterok on the array).
Prints the paths written.

*-l*, *--line* _LINE_
	The line file. Required.

*-a*, *--archive* _ARCHIVE_DIR_
	The folder of the span archives. Required.

*-o*, *--output* _DIR_
	The reports folder. Required.

*--lang* _LANG_
	The site's language (default *en*), as *report --lang*.

## passages

*strainwatch passages* [*-c* _CONFIG_] *-a* _ARCHIVE_ [*--period* _ID_] [*--span* _N_] [*--json*]

Lists the archived passages, ordered by start time: a table with a header line and
one line a passage (start UTC, passage id, span, the identified train with the
declared one in brackets when they disagree, speed in m/s with its standard
uncertainty, direction *up* or *down*, axles, vehicles, the weighed train mass in t
with its standard uncertainty, an em dash when not weighed, and flags), then a summary line
(passages, the trains with their counts, the mean weighed mass of each train). The
flags, comma-separated: *train-disagrees* (the declared train is another),
*faulty:*_ID_ (a gauge left out of the passage), *weak-free-vibration* (f1 and damping
not trusted), *heavy-bogie:V.B+X%* (bogie B of vehicle V carries X % more than its vehicle's other bogies,
above the configuration's *weighing.heavy_bogie_pct*, 7 % without *-c*).
A period without passages is an empty list with a note on standard error naming the
archive's periods (exit 0).

*-c*, *--config* _CONFIG_
	The configuration whose *weighing* section sets the heavy-bogie flag's level
	(default: none, the level 7 %).

*-a*, *--archive* _ARCHIVE_
	The archive. Required.

*--period* _ID_
	Only the passages of this monitoring period (default: every period).

*--span* _N_
	Only the passages of this span (default: every span).

*--json*
	A JSON array instead: one object a passage with the table's fields (numbers as
	they are stored, null when not measured), its faulty sensors, flags, axles
	(*position_m*, *bogie*, *vehicle*, *load_kN*, *load_u_kN*) and vehicles (*index*,
	*axles*, *mass_t*; no uncertainty per vehicle, the train's is *train_mass_u_kg*).

## trains learn

*strainwatch trains learn* *-a* _ARCHIVE_ *--passage* _ID_ *--name* _NAME_ [*--span* _N_] [*-o* _FILE_]

Writes a custom train for the configuration's *trains:* list (YAML) from a passage
whose train was in no library (train *unknown*, its axles, vehicles and static axle
loads measured at ingest): one car per measured vehicle, its axle positions from
the car front (m, to the millimetre) and measured axle loads (N), and a *source*
naming the passage, bridge, span, speed and date. Each car ends halfway across the
gap to the next vehicle's axles; the outer ends of the train lie as far beyond its
outer axles as the half gap next to them (2.5 m for a single vehicle), so the cars
give back the measured spacings. Append the output to a configuration without
*trains:*, or copy its list item under the existing one. Exit 65: no such passage
(on the span asked), a passage of a known train (named in the message), or a
passage whose axle loads were not all measured; 64: a bad name.

*-a*, *--archive* _ARCHIVE_
	The archive. Required.

*--passage* _ID_
	The passage id (as in the archive's *passages.passage*). Required.

*--name* _NAME_
	The train's name: letters, digits, underscores, hyphens and dots (a letter or
	digit first), at most 32 characters, not *unknown*. Required.

*--span* _N_
	The passage's span, when it was recorded on several.

*-o*, *--output* _FILE_
	Write the YAML to this file (atomically) and print its path, instead of
	writing it to standard output.

## config show

*strainwatch config show* [*-c* _CONFIG_]

Prints the effective configuration (the file or the built-in preset, with every
default filled in) as YAML, a start for a configuration of your own. Errors in a
configuration are reported with file, line and column (exit 78).

*-c*, *--config* _CONFIG_
	The bridge configuration to print.

# RECORD FORMATS

*strainwatch-record 1*
	The program's own CSV dialect, one file per passage and span: "# key: value"
	header lines (strainwatch-record: 1, bridge, span, passage, start_utc,
	sample_rate_hz, unit: microstrain, optionally train and speed_mps), then the
	column line *time_s* followed by the sensor ids of the configuration, then one
	line per sample with strain in microstrain, tension positive.

Logger dialects
	A logger's own CSV export is read as it comes when the configuration's
	*dialects:* list describes it: which file names it reads (an fnmatch pattern),
	delimiter, decimal separator, header lines and keys, units (microstrain,
	strain, nanostrain, or in the column names), time column or sample rate, span,
	a sidecar file of more keys, and column-to-sensor names.

HDF5
	*simulate --format hdf5* writes, and *ingest* reads, HDF5 files with the same
	content: a group /passages/_passage id_ per passage with the header as
	attributes, a *channels* dataset of sensor ids and a *strain_ue* dataset
	\[channels x samples] in microstrain. A file may hold many passages of one span.
	HDF5 files are read in a separate reader process with a time limit.

The archive is a SQLite database (tables passages, sensor_features, rejections,
baselines, calibrations, assessments, ...). All formats, the configuration keys and
the archive's tables are described in /usr/share/doc/strainwatch/README.md.

# EXIT STATUS

*0*
	Success.

*1*
	Finished, but some inputs were rejected (each named on standard error and kept
	in the archive); *run*: also when spans wait for a calibrated baseline.

*64*
	Command-line usage error (unknown option, a value out of range, unknown
	train, bad damage _SPEC_, a malformed *SOURCE_DATE_EPOCH* or Slurm variable).

*65*
	Bad input data (a record that cannot be read; *assess*, *calibrate*: no
	passages of the period, no baseline calibrated; *trains learn*: no such
	passage, a passage of a known train, axle loads not measured).

*66*
	Input missing or unreadable (e.g. an archive that does not exist).

*69*
	Command not in this version, or a service it needs is not available (an
	unknown *GALLIUM_DRIVER*).

*70*
	Internal error.

*73*
	Cannot create output (e.g. the output folder).

*74*
	Input/output error (e.g. disk full, a file size limit).

*75*
	Another *run* is at work on the same archive (named by its process id); try
	again later.

*78*
	Bad configuration (or template), named with file, line and column.

*run* with a span that failed exits with that failure's code after doing the other
spans, and names the bridge, span and shard on standard error.

# ENVIRONMENT

*LANGUAGE*, *LC_MESSAGES*, *LC_ALL*, *LANG*
	The language of the messages on the terminal and of *--help* (gettext's
	rules; e.g. LANGUAGE=zh_CN LC_ALL=C.UTF-8 for Chinese where no zh_CN locale
	is generated); the exit codes are the same in every language. The reports'
	language is *--lang*'s.

*STRAINWATCH_LOCALEDIR*
	The folder of the translation catalogues (_LANG_/LC_MESSAGES/strainwatch.mo)
	instead of the installed one.

*SOURCE_DATE_EPOCH*
	Seconds since 1970-01-01 UTC. When set, it is the time written in reports and
	PDF metadata and the ingest time in the archive (a rerun gives the same bytes),
	and the default period of *simulate*. A value that is not a non-negative
	integer is a usage error.

*SLURM_ARRAY_TASK_ID*, *SLURM_ARRAY_TASK_COUNT*, *SLURM_ARRAY_TASK_MIN*, *SLURM_ARRAY_TASK_MAX*
	Inside a Slurm array job, *run --line* without *--shard* does the share of
	this task: task _ID_ - _MIN_ + 1 of _COUNT_ (or of _MAX_ - _MIN_ + 1).

*SLURM_CPUS_PER_TASK*
	The default of *run --line --jobs* inside a Slurm job.

*GALLIUM_DRIVER*
	Mesa's driver for the off-screen 3-D girder; the renderer accepts only
	*llvmpipe* or *softpipe* and refuses another value (exit 69). *report* and *run*
	set it to *llvmpipe*, and *LP_NUM_THREADS* to *--render-threads*, before they
	render, so a value from the environment does not take effect there.

# FILES

_/etc/strainwatch/bridge.yaml_
	The configuration of the bridge the nightly service assesses.

_/var/lib/strainwatch/_
	The state of the nightly service: the archive and the reports.

_/usr/lib/systemd/system/strainwatch-nightly.service_, _/usr/lib/systemd/system/strainwatch-nightly.timer_
	The nightly job (*strainwatch run*) as a systemd service and the timer that
	starts it every night: *systemctl enable --now strainwatch-nightly.timer*.

_/usr/share/doc/strainwatch/examples/_
	Example configurations (a two-span bridge with a logger dialect), the nightly
	job for cron, and a whole line on a Slurm cluster.

_/usr/share/doc/strainwatch/README.md_
	The full description: the model, the configuration reference, the record
	formats, the archive, reliability.

# EXAMPLES

The whole pipeline on the built-in bridge:

```
strainwatch demo -o /tmp/demo
```

Start a configuration of your own and look at its modes:

```
strainwatch config show > my-bridge.yaml
strainwatch modes -c my-bridge.yaml
```

Simulate a healthy month and a degraded one, ingest, calibrate, assess, report:

```
strainwatch simulate -o healthy/ --period 2026-10 --passages 30 --seed 2
strainwatch simulate -o damaged/ --period 2026-12 \\
    --damage span=2,x=15.75,length=1.0,alpha=0.30
strainwatch ingest -a archive.db healthy/ damaged/
strainwatch passages -a archive.db --period 2026-12
strainwatch calibrate -a archive.db --baseline 2026-10
strainwatch assess -a archive.db --period 2026-12 -o 2026-12.json
strainwatch report -a archive.db --period 2026-12 -o reports/ --lang zh-CN
```

The nightly job on one bridge:

```
strainwatch run -c /etc/strainwatch/bridge.yaml -a /var/lib/strainwatch/archive.db \\
    --inbox /srv/monitoring/inbox -o /var/lib/strainwatch/reports
```

A railway line in 16 shards, then its overviews:

```
strainwatch run --line line.yaml -a archives/ --inbox /srv/inbox -o reports/ --shard 3/16
strainwatch index --line line.yaml -a archives/ -o reports/
```

# SEE ALSO

*sqlite3*(1), *h5dump*(1), *systemctl*(1), *systemd.timer*(5), *sbatch*(1)

/usr/share/doc/strainwatch/README.md

# AUTHORS

The strainwatch developers.
