/* Loading the configuration: the libcyaml schema, translation of libcyaml's
 * diagnostics into FILE:LINE:COLUMN messages, built-in presets. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config-private.h"

const cyaml_strval_t config_bearing_sv[2] = {{"fixed", SW_BEARING_FIXED}, {"sliding", SW_BEARING_SLIDING}};
const cyaml_strval_t config_role_sv[4] = {
    {"top", SW_PLATE_TOP}, {"web", SW_PLATE_WEB}, {"bottom", SW_PLATE_BOTTOM}, {"other", SW_PLATE_OTHER}};
const cyaml_strval_t config_track_sv[1] = {{"crts3", SW_TRACK_CRTS3}};
const cyaml_strval_t config_contact_sv[2] = {{"elastic", SW_CONTACT_ELASTIC}, {"rigid", SW_CONTACT_RIGID}};
const cyaml_strval_t config_spectrum_sv[4] = {{"tbt3352", SW_SPECTRUM_TBT3352},
                                              {"german-low", SW_SPECTRUM_GERMAN_LOW},
                                              {"german-high", SW_SPECTRUM_GERMAN_HIGH},
                                              {"none", SW_SPECTRUM_NONE}};
const cyaml_strval_t config_period_sv[3] = {
    {"month", SW_PERIOD_MONTH}, {"week", SW_PERIOD_WEEK}, {"day", SW_PERIOD_DAY}};

const char *config_enum_name(const cyaml_strval_t *sv, size_t n, int value) {
  for (size_t i = 0; i < n; i++)
    if (sv[i].val == value) return sv[i].str;
  return "?";
}

#define NSV(a) (sizeof(a) / sizeof((a)[0]))
#define REQ CYAML_FLAG_DEFAULT
#define OPT CYAML_FLAG_OPTIONAL
#define STR(key, flags, type, member)                                                                        \
  CYAML_FIELD_STRING_PTR(key, (flags) | CYAML_FLAG_POINTER, type, member, 0, 256)
#define ENUMF(key, flags, type, member, sv)                                                                  \
  CYAML_FIELD_ENUM(key, (flags) | CYAML_FLAG_STRICT, type, member, sv, NSV(sv))
/* Loading ignores it; "config show" (write.c) writes these mappings and sequences on
 * one line, {key: value, ...} and [a, b]. */
#define FLOW CYAML_FLAG_FLOW

/* Limits on list sizes keep a hostile file from exhausting memory. */
#define MAX_SPANS 1000
#define MAX_PLATES 64
#define MAX_SENSORS 10000
#define MAX_DAMAGE 1000
#define MAX_SHARES 64
#define MAX_CARS 64
#define MAX_AXLES 256
#define MAX_CURVES 1000 /* the built-in table's limit too */
#define MAX_DETAILS 1000
_Static_assert(MAX_SENSORS <= SW_YAML_MAX_ENTRIES, "the index must let the longest list through");

static const cyaml_schema_field_t plate_fields[] = {
    STR("name", REQ, sw_cfg_plate_t, name),
    ENUMF("role", REQ, sw_cfg_plate_t, role, config_role_sv),
    CYAML_FIELD_FLOAT("width_m", REQ, sw_cfg_plate_t, width_m),
    CYAML_FIELD_FLOAT("thickness_m", REQ, sw_cfg_plate_t, thickness_m),
    CYAML_FIELD_FLOAT("z_m", REQ, sw_cfg_plate_t, z_m),
    CYAML_FIELD_FLOAT("E_Pa", REQ, sw_cfg_plate_t, E_Pa),
    CYAML_FIELD_END};
static const cyaml_schema_value_t plate_schema = {CYAML_VALUE_MAPPING(FLOW, sw_cfg_plate_t, plate_fields)};

static const cyaml_schema_field_t section_fields[] = {
    CYAML_FIELD_SEQUENCE("plates", CYAML_FLAG_POINTER, sw_cfg_section_t, plates, &plate_schema, 1,
                         MAX_PLATES),
    CYAML_FIELD_FLOAT("mass_kg_m", REQ, sw_cfg_section_t, mass_kg_m),
    CYAML_FIELD_FLOAT("damping_ratio", REQ, sw_cfg_section_t, damping_ratio),
    CYAML_FIELD_FLOAT("stiffness_factor", OPT, sw_cfg_section_t, stiffness_factor), CYAML_FIELD_END};

static const cyaml_schema_field_t bearings_fields[] = {
    ENUMF("start", REQ, sw_cfg_bearings_t, start, config_bearing_sv),
    ENUMF("end", REQ, sw_cfg_bearings_t, end, config_bearing_sv), CYAML_FIELD_END};

static const cyaml_schema_field_t span_fields[] = {
    CYAML_FIELD_FLOAT("length_m", REQ, sw_cfg_span_t, length_m),
    CYAML_FIELD_FLOAT("span_m", REQ, sw_cfg_span_t, span_m),
    CYAML_FIELD_MAPPING("bearings", REQ | FLOW, sw_cfg_span_t, bearings, bearings_fields),
    CYAML_FIELD_FLOAT("stiffness_factor", OPT, sw_cfg_span_t, stiffness_factor),
    CYAML_FIELD_FLOAT("mass_kg_m", OPT, sw_cfg_span_t, mass_kg_m),
    CYAML_FIELD_FLOAT("damping_ratio", OPT, sw_cfg_span_t, damping_ratio),
    CYAML_FIELD_END};
static const cyaml_schema_value_t span_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, sw_cfg_span_t, span_fields)};

static const cyaml_schema_field_t bridge_fields[] = {
    STR("name", REQ, sw_cfg_bridge_t, name),
    CYAML_FIELD_FLOAT("joint_gap_m", OPT, sw_cfg_bridge_t, joint_gap_m),
    CYAML_FIELD_MAPPING("section", REQ, sw_cfg_bridge_t, section, section_fields),
    CYAML_FIELD_SEQUENCE("spans", CYAML_FLAG_POINTER, sw_cfg_bridge_t, spans, &span_schema, 1, MAX_SPANS),
    CYAML_FIELD_END};

/* Sensors' kinds; a dialect's columns may also be "ignore" (validate.c refuses it
 * for a sensor). */
static const cyaml_strval_t config_kind_sv[5] = {{"strain", SW_CFG_KIND_STRAIN},
                                                 {"displacement", SW_CFG_KIND_DISPLACEMENT},
                                                 {"temperature", SW_CFG_KIND_TEMPERATURE},
                                                 {"acceleration", SW_CFG_KIND_ACCELERATION},
                                                 {"ignore", SW_CFG_KIND_IGNORE}};

static const cyaml_schema_field_t sensor_fields[] = {
    STR("id", REQ, sw_cfg_sensor_t, id),
    CYAML_FIELD_UINT("span", REQ, sw_cfg_sensor_t, span),
    CYAML_FIELD_FLOAT("x_m", REQ, sw_cfg_sensor_t, x_m),
    STR("fibre", OPT, sw_cfg_sensor_t, fibre),
    CYAML_FIELD_FLOAT("gauge_m", OPT, sw_cfg_sensor_t, gauge_m),
    ENUMF("kind", OPT, sw_cfg_sensor_t, kind, config_kind_sv),
    CYAML_FIELD_END};
static const cyaml_schema_value_t sensor_schema = {CYAML_VALUE_MAPPING(FLOW, sw_cfg_sensor_t, sensor_fields)};

static const cyaml_schema_field_t damage_fields[] = {
    CYAML_FIELD_UINT("span", REQ, sw_cfg_damage_t, span), CYAML_FIELD_FLOAT("x_m", REQ, sw_cfg_damage_t, x_m),
    CYAML_FIELD_FLOAT("length_m", REQ, sw_cfg_damage_t, length_m),
    CYAML_FIELD_FLOAT("alpha", REQ, sw_cfg_damage_t, alpha), CYAML_FIELD_END};
static const cyaml_schema_value_t damage_schema = {CYAML_VALUE_MAPPING(FLOW, sw_cfg_damage_t, damage_fields)};

static const cyaml_schema_field_t mesh_fields[] = {
    CYAML_FIELD_FLOAT("max_element_m", OPT, sw_cfg_mesh_t, max_element_m),
    CYAML_FIELD_UINT("modes", OPT, sw_cfg_mesh_t, modes), CYAML_FIELD_END};

static const cyaml_schema_field_t share_fields[] = {
    STR("name", REQ, sw_cfg_train_share_t, name),
    CYAML_FIELD_FLOAT("share", REQ, sw_cfg_train_share_t, share), CYAML_FIELD_END};
static const cyaml_schema_value_t share_schema = {
    CYAML_VALUE_MAPPING(FLOW, sw_cfg_train_share_t, share_fields)};

static const cyaml_schema_field_t traffic_fields[] = {
    CYAML_FIELD_SEQUENCE("trains", CYAML_FLAG_POINTER | OPT, sw_cfg_traffic_t, trains, &share_schema, 1,
                         MAX_SHARES),
    CYAML_FIELD_FLOAT("speed_min_mps", OPT, sw_cfg_traffic_t, speed_min_mps),
    CYAML_FIELD_FLOAT("speed_max_mps", OPT, sw_cfg_traffic_t, speed_max_mps),
    CYAML_FIELD_SEQUENCE("loads", CYAML_FLAG_POINTER | OPT, sw_cfg_traffic_t, loads, &share_schema, 1,
                         MAX_SHARES),
    CYAML_FIELD_END};

static const cyaml_schema_field_t track_fields[] = {
    ENUMF("model", OPT, sw_cfg_track_t, model, config_track_sv),
    ENUMF("contact", OPT, sw_cfg_track_t, contact, config_contact_sv), CYAML_FIELD_END};

static const cyaml_schema_field_t irregularity_fields[] = {
    ENUMF("spectrum", OPT, sw_cfg_irregularity_t, spectrum, config_spectrum_sv),
    CYAML_FIELD_FLOAT("min_wavelength_m", OPT, sw_cfg_irregularity_t, min_wavelength_m),
    CYAML_FIELD_FLOAT("max_wavelength_m", OPT, sw_cfg_irregularity_t, max_wavelength_m), CYAML_FIELD_END};

static const cyaml_schema_field_t records_fields[] = {
    CYAML_FIELD_FLOAT("rate_hz", OPT, sw_cfg_records_t, rate_hz),
    CYAML_FIELD_FLOAT("window_s", OPT, sw_cfg_records_t, window_s),
    CYAML_FIELD_FLOAT("trigger_distance_m", OPT, sw_cfg_records_t, trigger_distance_m),
    CYAML_FIELD_FLOAT("noise_ue", OPT, sw_cfg_records_t, noise_ue),
    CYAML_FIELD_FLOAT("drift_ue", OPT, sw_cfg_records_t, drift_ue),
    CYAML_FIELD_FLOAT("offset_ue", OPT, sw_cfg_records_t, offset_ue),
    STR("dialect", OPT, sw_cfg_records_t, dialect),
    CYAML_FIELD_END};

static const cyaml_schema_field_t simulation_fields[] = {
    CYAML_FIELD_FLOAT("step_s", OPT, sw_cfg_simulation_t, step_s),
    CYAML_FIELD_FLOAT("approach_m", OPT, sw_cfg_simulation_t, approach_m),
    CYAML_FIELD_FLOAT("modes_max_hz", OPT, sw_cfg_simulation_t, modes_max_hz), CYAML_FIELD_END};

static const cyaml_schema_field_t environment_fields[] = {
    CYAML_FIELD_BOOL("enabled", OPT, sw_cfg_environment_t, enabled),
    CYAML_FIELD_FLOAT("annual_mean_c", OPT, sw_cfg_environment_t, annual_mean_c),
    CYAML_FIELD_FLOAT("annual_amplitude_c", OPT, sw_cfg_environment_t, annual_amplitude_c),
    CYAML_FIELD_FLOAT("coldest_day", OPT, sw_cfg_environment_t, coldest_day),
    CYAML_FIELD_FLOAT("daily_amplitude_c", OPT, sw_cfg_environment_t, daily_amplitude_c),
    CYAML_FIELD_FLOAT("warmest_hour_utc", OPT, sw_cfg_environment_t, warmest_hour_utc),
    CYAML_FIELD_FLOAT("weather_sd_c", OPT, sw_cfg_environment_t, weather_sd_c),
    CYAML_FIELD_FLOAT("weather_correlation_days", OPT, sw_cfg_environment_t, weather_correlation_days),
    CYAML_FIELD_FLOAT("girder_lag_h", OPT, sw_cfg_environment_t, girder_lag_h),
    CYAML_FIELD_FLOAT("reference_c", OPT, sw_cfg_environment_t, reference_c),
    CYAML_FIELD_FLOAT("E_per_c", OPT, sw_cfg_environment_t, E_per_c),
    CYAML_FIELD_FLOAT("frozen_below_c", OPT, sw_cfg_environment_t, frozen_below_c),
    CYAML_FIELD_FLOAT("freeze_ramp_c", OPT, sw_cfg_environment_t, freeze_ramp_c),
    CYAML_FIELD_FLOAT("frozen_restraint", OPT, sw_cfg_environment_t, frozen_restraint),
    CYAML_FIELD_FLOAT("temperature_noise_c", OPT, sw_cfg_environment_t, temperature_noise_c),
    CYAML_FIELD_FLOAT("temperature_channel_noise_c", OPT, sw_cfg_environment_t, temperature_channel_noise_c),
    CYAML_FIELD_END};

static const cyaml_schema_field_t calibration_fields[] = {
    CYAML_FIELD_FLOAT("alpha_min_pct", OPT, sw_cfg_calibration_t, alpha_min_pct),
    CYAML_FIELD_FLOAT("alpha_max_pct", OPT, sw_cfg_calibration_t, alpha_max_pct),
    CYAML_FIELD_FLOAT("alpha_step_pct", OPT, sw_cfg_calibration_t, alpha_step_pct),
    CYAML_FIELD_FLOAT("zone_length_m", OPT, sw_cfg_calibration_t, zone_length_m),
    CYAML_FIELD_UINT("fit_degree", OPT, sw_cfg_calibration_t, fit_degree),
    CYAML_FIELD_FLOAT("model_sigma_pct", OPT, sw_cfg_calibration_t, model_sigma_pct),
    CYAML_FIELD_END};

static const cyaml_schema_field_t assessment_fields[] = {
    ENUMF("period", OPT, sw_cfg_assessment_t, period, config_period_sv),
    CYAML_FIELD_FLOAT("alert_alpha_pct", OPT, sw_cfg_assessment_t, alert_alpha_pct),
    CYAML_FIELD_FLOAT("watch_alpha_pct", OPT, sw_cfg_assessment_t, watch_alpha_pct),
    CYAML_FIELD_BOOL("watch_on_f1_drop", OPT, sw_cfg_assessment_t, watch_on_f1_drop),
    CYAML_FIELD_FLOAT("beta_max_halfwidth_pct", OPT, sw_cfg_assessment_t, beta_max_halfwidth_pct),
    CYAML_FIELD_FLOAT("fault_separation_z", OPT, sw_cfg_assessment_t, fault_separation_z),
    CYAML_FIELD_FLOAT("redundant_within_m", OPT, sw_cfg_assessment_t, redundant_within_m),
    STR("baseline", OPT, sw_cfg_assessment_t, baseline),
    CYAML_FIELD_MAPPING("calibration", OPT, sw_cfg_assessment_t, calibration, calibration_fields),
    CYAML_FIELD_END};

static const cyaml_schema_value_t float_entry = {CYAML_VALUE_FLOAT(CYAML_FLAG_DEFAULT, double)};

static const cyaml_schema_field_t suspension_fields[] = {
    STR("name", REQ, sw_cfg_suspension_t, name),
    CYAML_FIELD_FLOAT("wheelset_kg", REQ, sw_cfg_suspension_t, wheelset_kg),
    CYAML_FIELD_FLOAT("bogie_kg", REQ, sw_cfg_suspension_t, bogie_kg),
    CYAML_FIELD_FLOAT("bogie_pitch_kgm2", REQ, sw_cfg_suspension_t, bogie_pitch_kgm2),
    CYAML_FIELD_FLOAT("body_pitch_radius_m", REQ, sw_cfg_suspension_t, body_pitch_radius_m),
    CYAML_FIELD_FLOAT("k1_N_m", REQ, sw_cfg_suspension_t, k1_N_m),
    CYAML_FIELD_FLOAT("c1_Ns_m", REQ, sw_cfg_suspension_t, c1_Ns_m),
    CYAML_FIELD_FLOAT("k2_N_m", REQ, sw_cfg_suspension_t, k2_N_m),
    CYAML_FIELD_FLOAT("c2_Ns_m", REQ, sw_cfg_suspension_t, c2_Ns_m),
    CYAML_FIELD_END};
static const cyaml_schema_value_t suspension_schema = {
    CYAML_VALUE_MAPPING(FLOW, sw_cfg_suspension_t, suspension_fields)};

static const cyaml_schema_field_t car_fields[] = {
    STR("name", OPT, sw_cfg_car_t, name),
    CYAML_FIELD_FLOAT("length_m", REQ, sw_cfg_car_t, length_m),
    CYAML_FIELD_SEQUENCE("axles_m", CYAML_FLAG_POINTER | FLOW, sw_cfg_car_t, axles_m, &float_entry, 1,
                         MAX_AXLES),
    CYAML_FIELD_FLOAT("curb_kg", OPT, sw_cfg_car_t, curb_kg),
    CYAML_FIELD_UINT("seats", OPT, sw_cfg_car_t, seats),
    STR("suspension", OPT, sw_cfg_car_t, suspension),
    CYAML_FIELD_SEQUENCE("axle_loads_N", CYAML_FLAG_POINTER | OPT | FLOW, sw_cfg_car_t, axle_loads_N,
                         &float_entry, 1, MAX_AXLES),
    CYAML_FIELD_END};
static const cyaml_schema_value_t car_schema = {CYAML_VALUE_MAPPING(FLOW, sw_cfg_car_t, car_fields)};

static const cyaml_schema_field_t load_factor_fields[] = {
    CYAML_FIELD_FLOAT("empty", REQ, sw_cfg_load_factors_t, empty),
    CYAML_FIELD_FLOAT("partial", REQ, sw_cfg_load_factors_t, partial),
    CYAML_FIELD_FLOAT("normal", REQ, sw_cfg_load_factors_t, normal),
    CYAML_FIELD_FLOAT("full", REQ, sw_cfg_load_factors_t, full), CYAML_FIELD_END};

static const cyaml_schema_field_t train_fields[] = {
    STR("name", REQ, sw_cfg_train_t, name),
    CYAML_FIELD_STRING_PTR("source", OPT | CYAML_FLAG_POINTER, sw_cfg_train_t, source, 0, 4096),
    CYAML_FIELD_FLOAT("passenger_kg", OPT, sw_cfg_train_t, passenger_kg),
    CYAML_FIELD_MAPPING("load_factors", OPT | FLOW, sw_cfg_train_t, load_factors, load_factor_fields),
    CYAML_FIELD_SEQUENCE("suspensions", CYAML_FLAG_POINTER | OPT, sw_cfg_train_t, suspensions,
                         &suspension_schema, 1, MAX_SHARES),
    CYAML_FIELD_SEQUENCE("cars", CYAML_FLAG_POINTER, sw_cfg_train_t, cars, &car_schema, 1, MAX_CARS),
    CYAML_FIELD_END};
static const cyaml_schema_value_t train_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, sw_cfg_train_t, train_fields)};

static const cyaml_schema_field_t hslm_fields[] = {
    STR("name", REQ, sw_cfg_hslm_t, name),
    CYAML_FIELD_UINT("coaches", REQ, sw_cfg_hslm_t, coaches),
    CYAML_FIELD_FLOAT("coach_m", REQ, sw_cfg_hslm_t, coach_m),
    CYAML_FIELD_FLOAT("bogie_axle_m", REQ, sw_cfg_hslm_t, bogie_axle_m),
    CYAML_FIELD_FLOAT("axle_kN", REQ, sw_cfg_hslm_t, axle_kN),
    CYAML_FIELD_END};
static const cyaml_schema_value_t hslm_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, sw_cfg_hslm_t, hslm_fields)};

static const cyaml_schema_field_t library_fields[] = {
    CYAML_FIELD_SEQUENCE("trains", CYAML_FLAG_POINTER, sw_train_library_t, trains, &train_schema, 1,
                         MAX_SHARES),
    CYAML_FIELD_SEQUENCE("hslm", CYAML_FLAG_POINTER | OPT, sw_train_library_t, hslm, &hslm_schema, 1,
                         MAX_SHARES),
    CYAML_FIELD_STRING_PTR("hslm_source", OPT | CYAML_FLAG_POINTER, sw_train_library_t, hslm_source, 0, 4096),
    CYAML_FIELD_END};
static const cyaml_schema_value_t library_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, sw_train_library_t, library_fields)};

static const cyaml_strval_t unit_sv[] = {{"microstrain", SW_CFG_UNIT_MICROSTRAIN},
                                         {"strain", SW_CFG_UNIT_STRAIN},
                                         {"nanostrain", SW_CFG_UNIT_NANOSTRAIN}};

static const cyaml_strval_t gauge_bridge_sv[] = {{"none", SW_CFG_GAUGE_BRIDGE_NONE},
                                                 {"quarter", SW_CFG_GAUGE_BRIDGE_QUARTER},
                                                 {"half-bending", SW_CFG_GAUGE_BRIDGE_HALF_BENDING},
                                                 {"half-poisson", SW_CFG_GAUGE_BRIDGE_HALF_POISSON},
                                                 {"full-bending", SW_CFG_GAUGE_BRIDGE_FULL_BENDING},
                                                 {"full-poisson", SW_CFG_GAUGE_BRIDGE_FULL_POISSON}};

static const cyaml_schema_field_t column_fields[] = {
    STR("column", OPT, sw_cfg_column_t, column),
    CYAML_FIELD_UINT("index", OPT, sw_cfg_column_t, index),
    STR("id", OPT, sw_cfg_column_t, id),
    STR("sensor", OPT, sw_cfg_column_t, sensor),
    ENUMF("kind", OPT, sw_cfg_column_t, kind, config_kind_sv),
    STR("unit", OPT, sw_cfg_column_t, unit),
    ENUMF("bridge", OPT, sw_cfg_column_t, bridge, gauge_bridge_sv),
    CYAML_FIELD_FLOAT("gauge_factor", OPT, sw_cfg_column_t, gauge_factor),
    CYAML_FIELD_FLOAT("poisson", OPT, sw_cfg_column_t, poisson),
    CYAML_FIELD_BOOL("linearised", OPT, sw_cfg_column_t, linearised),
    CYAML_FIELD_BOOL("invert", OPT, sw_cfg_column_t, invert),
    CYAML_FIELD_END};
static const cyaml_schema_value_t column_schema = {CYAML_VALUE_MAPPING(FLOW, sw_cfg_column_t, column_fields)};

static const cyaml_schema_value_t time_column_schema = {CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, 256)};

static const cyaml_schema_field_t keys_fields[] = {
    STR("start_utc", OPT, sw_cfg_dialect_keys_t, start_utc),
    STR("passage", OPT, sw_cfg_dialect_keys_t, passage),
    STR("train", OPT, sw_cfg_dialect_keys_t, train),
    STR("speed_mps", OPT, sw_cfg_dialect_keys_t, speed_mps),
    STR("span", OPT, sw_cfg_dialect_keys_t, span),
    STR("rate_hz", OPT, sw_cfg_dialect_keys_t, rate_hz),
    STR("bridge", OPT, sw_cfg_dialect_keys_t, bridge),
    STR("temperature_c", OPT, sw_cfg_dialect_keys_t, temperature_c),
    CYAML_FIELD_END};

static const cyaml_schema_field_t matlab_fields[] = {
    STR("labels", OPT, sw_cfg_matlab_t, labels), STR("data", OPT, sw_cfg_matlab_t, data),
    STR("rate", OPT, sw_cfg_matlab_t, rate),     STR("time", OPT, sw_cfg_matlab_t, time),
    STR("start", OPT, sw_cfg_matlab_t, start),   CYAML_FIELD_END};

static const cyaml_strval_t format_sv[] = {{"csv", SW_CFG_FORMAT_CSV}, {"matlab", SW_CFG_FORMAT_MATLAB}};

static const cyaml_schema_field_t dialect_fields[] = {
    STR("name", REQ, sw_cfg_dialect_t, name),
    STR("files", REQ, sw_cfg_dialect_t, files),
    STR("delimiter", OPT, sw_cfg_dialect_t, delimiter),
    STR("decimal", OPT, sw_cfg_dialect_t, decimal),
    CYAML_FIELD_UINT("header_lines", OPT, sw_cfg_dialect_t, header_lines),
    STR("comment_prefix", OPT, sw_cfg_dialect_t, comment_prefix),
    CYAML_FIELD_BOOL("unit_in_names", OPT, sw_cfg_dialect_t, unit_in_names),
    ENUMF("unit", OPT, sw_cfg_dialect_t, unit, unit_sv),
    STR("time_column", OPT, sw_cfg_dialect_t, time_column),
    CYAML_FIELD_SEQUENCE("time_columns", CYAML_FLAG_POINTER | OPT | FLOW, sw_cfg_dialect_t, time_columns,
                         &time_column_schema, 1, SW_CFG_MAX_TIME_COLUMNS),
    STR("time_format", OPT, sw_cfg_dialect_t, time_format),
    STR("time_zone", OPT, sw_cfg_dialect_t, time_zone),
    CYAML_FIELD_FLOAT("time_tolerance", OPT, sw_cfg_dialect_t, time_tolerance),
    CYAML_FIELD_FLOAT("rate_hz", OPT, sw_cfg_dialect_t, rate_hz),
    CYAML_FIELD_UINT("span", OPT, sw_cfg_dialect_t, span),
    STR("bridge", OPT, sw_cfg_dialect_t, bridge),
    STR("sidecar", OPT, sw_cfg_dialect_t, sidecar),
    CYAML_FIELD_MAPPING("keys", OPT, sw_cfg_dialect_t, keys, keys_fields),
    CYAML_FIELD_BOOL("ignore_unknown_columns", OPT, sw_cfg_dialect_t, ignore_unknown_columns),
    CYAML_FIELD_SEQUENCE("columns", CYAML_FLAG_POINTER | OPT, sw_cfg_dialect_t, columns, &column_schema, 1,
                         MAX_SENSORS),
    CYAML_FIELD_UINT("time_index", OPT, sw_cfg_dialect_t, time_index),
    STR("rate_from", OPT, sw_cfg_dialect_t, rate_from),
    ENUMF("format", OPT, sw_cfg_dialect_t, format, format_sv),
    CYAML_FIELD_MAPPING_PTR("matlab", OPT, sw_cfg_dialect_t, matlab, matlab_fields),
    CYAML_FIELD_END};
static const cyaml_schema_value_t dialect_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, sw_cfg_dialect_t, dialect_fields)};

/* ---- fatigue (issue 20) ---- */

/* An S-N curve: a row of assets/codes/fatigue-sn.yaml (sw_sn_table_load) and an entry
 * of the configuration's fatigue.curves. */
static const cyaml_schema_field_t sn_curve_fields[] = {
    STR("id", REQ, sw_cfg_sn_curve_t, id),
    STR("name", OPT, sw_cfg_sn_curve_t, name),
    STR("source", OPT, sw_cfg_sn_curve_t, source),
    CYAML_FIELD_FLOAT("N_ref", REQ, sw_cfg_sn_curve_t, N_ref),
    CYAML_FIELD_FLOAT("delta_sigma_ref_MPa", REQ, sw_cfg_sn_curve_t, delta_sigma_ref_MPa),
    CYAML_FIELD_FLOAT("m1", REQ, sw_cfg_sn_curve_t, m1),
    CYAML_FIELD_FLOAT("N_knee", OPT, sw_cfg_sn_curve_t, N_knee),
    CYAML_FIELD_FLOAT("m2", OPT, sw_cfg_sn_curve_t, m2),
    CYAML_FIELD_FLOAT("N_cutoff", OPT, sw_cfg_sn_curve_t, N_cutoff),
    CYAML_FIELD_FLOAT("gamma_M", OPT, sw_cfg_sn_curve_t, gamma_M),
    CYAML_FIELD_FLOAT("gamma_F", OPT, sw_cfg_sn_curve_t, gamma_F),
    CYAML_FIELD_END};
static const cyaml_schema_value_t sn_curve_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_FLOW, sw_cfg_sn_curve_t, sn_curve_fields)};

static const cyaml_schema_field_t fatigue_detail_fields[] = {
    STR("name", REQ, sw_cfg_fatigue_detail_t, name),
    CYAML_FIELD_UINT("span", REQ, sw_cfg_fatigue_detail_t, span),
    CYAML_FIELD_FLOAT("x_m", OPT, sw_cfg_fatigue_detail_t, x_m),
    CYAML_FIELD_FLOAT("z_m", OPT, sw_cfg_fatigue_detail_t, z_m),
    STR("gauge", OPT, sw_cfg_fatigue_detail_t, gauge),
    CYAML_FIELD_FLOAT("E_Pa", REQ, sw_cfg_fatigue_detail_t, E_Pa),
    STR("curve", REQ, sw_cfg_fatigue_detail_t, curve),
    CYAML_FIELD_FLOAT("gamma_M", OPT, sw_cfg_fatigue_detail_t, gamma_M),
    CYAML_FIELD_FLOAT("gamma_F", OPT, sw_cfg_fatigue_detail_t, gamma_F),
    CYAML_FIELD_END};
static const cyaml_schema_value_t fatigue_detail_schema = {
    CYAML_VALUE_MAPPING(FLOW, sw_cfg_fatigue_detail_t, fatigue_detail_fields)};

static const cyaml_schema_field_t fatigue_fields[] = {
    CYAML_FIELD_SEQUENCE("curves", CYAML_FLAG_POINTER | OPT, sw_cfg_fatigue_t, curves, &sn_curve_schema, 0,
                         MAX_CURVES),
    CYAML_FIELD_SEQUENCE("details", CYAML_FLAG_POINTER | OPT, sw_cfg_fatigue_t, details,
                         &fatigue_detail_schema, 0, MAX_DETAILS),
    CYAML_FIELD_FLOAT("traffic_growth", OPT, sw_cfg_fatigue_t, traffic_growth),
    CYAML_FIELD_FLOAT("trains_per_day", OPT, sw_cfg_fatigue_t, trains_per_day),
    CYAML_FIELD_FLOAT("damage_before", OPT, sw_cfg_fatigue_t, damage_before),
    CYAML_FIELD_FLOAT("damage_watch", OPT, sw_cfg_fatigue_t, damage_watch),
    CYAML_FIELD_FLOAT("life_watch_years", OPT, sw_cfg_fatigue_t, life_watch_years),
    CYAML_FIELD_FLOAT("life_cap_years", OPT, sw_cfg_fatigue_t, life_cap_years),
    CYAML_FIELD_FLOAT("gate_noise", OPT, sw_cfg_fatigue_t, gate_noise),
    CYAML_FIELD_END};

/* Every table's order is also the order "config show" writes the keys in. */
/* ---- weighing (issue 21) ---- */

const cyaml_strval_t config_load_norm_sv[2] = {{"median_ratio", SW_LOAD_NORM_MEDIAN_RATIO},
                                               {"weighed", SW_LOAD_NORM_WEIGHED}};

static const cyaml_schema_field_t weighing_fields[] = {
    CYAML_FIELD_FLOAT("heavy_bogie_pct", OPT, sw_cfg_weighing_t, heavy_bogie_pct),
    CYAML_FIELD_FLOAT("imbalance_pct", OPT, sw_cfg_weighing_t, imbalance_pct),
    CYAML_FIELD_FLOAT("axle_limit_kN", OPT, sw_cfg_weighing_t, axle_limit_kN),
    CYAML_FIELD_FLOAT("vehicle_limit_t", OPT, sw_cfg_weighing_t, vehicle_limit_t),
    CYAML_FIELD_FLOAT("trusted_u_pct", OPT, sw_cfg_weighing_t, trusted_u_pct),
    CYAML_FIELD_FLOAT("model_u_pct", OPT, sw_cfg_weighing_t, model_u_pct),
    ENUMF("normalise", OPT, sw_cfg_weighing_t, normalise, config_load_norm_sv),
    CYAML_FIELD_END};

/* ---- notify (issue 24) ---- */

const cyaml_strval_t config_notify_on_sv[2] = {{"condition", SW_NOTIFY_ON_CONDITION},
                                               {"gauge", SW_NOTIFY_ON_GAUGE}};
static const cyaml_schema_value_t notify_arg_schema = {CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, 4096)};
static const cyaml_schema_value_t notify_on_schema = {
    CYAML_VALUE_ENUM(CYAML_FLAG_STRICT, sw_notify_on_t, config_notify_on_sv, NSV(config_notify_on_sv))};
static const cyaml_schema_value_t mail_to_schema = {CYAML_VALUE_STRING(CYAML_FLAG_POINTER, char, 0, 256)};

static const cyaml_schema_field_t mail_fields[] = {
    CYAML_FIELD_SEQUENCE("to", CYAML_FLAG_POINTER | OPT | FLOW, sw_cfg_mail_t, to, &mail_to_schema, 0,
                         SW_CFG_NOTIFY_MAX_RECIPIENTS),
    STR("from", OPT, sw_cfg_mail_t, from), STR("sendmail", OPT, sw_cfg_mail_t, sendmail), CYAML_FIELD_END};

static const cyaml_schema_field_t notify_fields[] = {
    CYAML_FIELD_SEQUENCE("command", CYAML_FLAG_POINTER | OPT | FLOW, sw_cfg_notify_t, command,
                         &notify_arg_schema, 0, SW_CFG_NOTIFY_MAX_ARGS),
    CYAML_FIELD_SEQUENCE("events", CYAML_FLAG_POINTER | OPT | FLOW, sw_cfg_notify_t, events,
                         &notify_on_schema, 1, NSV(config_notify_on_sv)),
    CYAML_FIELD_FLOAT("timeout_s", OPT, sw_cfg_notify_t, timeout_s),
    CYAML_FIELD_MAPPING("mail", OPT, sw_cfg_notify_t, mail, mail_fields), CYAML_FIELD_END};

bool sw_config_notify_on(const sw_cfg_notify_t *n, sw_notify_on_t on) {
  for (unsigned i = 0; i < n->events_count; i++)
    if (n->events[i] == on) return true;
  return false;
}

/* ---- the gauges' health (issue 24) ---- */

static const cyaml_schema_field_t health_fields[] = {
    CYAML_FIELD_FLOAT("min_usable_pct", OPT, sw_cfg_health_t, min_usable_pct),
    CYAML_FIELD_FLOAT("noise_factor", OPT, sw_cfg_health_t, noise_factor),
    CYAML_FIELD_FLOAT("noise_floor_ue", OPT, sw_cfg_health_t, noise_floor_ue),
    CYAML_FIELD_FLOAT("offset_drift_ue_month", OPT, sw_cfg_health_t, offset_drift_ue_month),
    CYAML_FIELD_FLOAT("sensitivity_pct", OPT, sw_cfg_health_t, sensitivity_pct),
    CYAML_FIELD_UINT("min_passages", OPT, sw_cfg_health_t, min_passages),
    CYAML_FIELD_END};

static const cyaml_schema_field_t top_fields[] = {
    CYAML_FIELD_MAPPING("bridge", REQ, sw_config_t, bridge, bridge_fields),
    CYAML_FIELD_SEQUENCE("sensors", CYAML_FLAG_POINTER | OPT, sw_config_t, sensors, &sensor_schema, 0,
                         MAX_SENSORS),
    CYAML_FIELD_SEQUENCE("damage", CYAML_FLAG_POINTER | OPT, sw_config_t, damage, &damage_schema, 0,
                         MAX_DAMAGE),
    CYAML_FIELD_MAPPING("mesh", OPT, sw_config_t, mesh, mesh_fields),
    CYAML_FIELD_MAPPING("traffic", OPT, sw_config_t, traffic, traffic_fields),
    CYAML_FIELD_MAPPING("track", OPT, sw_config_t, track, track_fields),
    CYAML_FIELD_MAPPING("irregularity", OPT, sw_config_t, irregularity, irregularity_fields),
    CYAML_FIELD_MAPPING("records", OPT, sw_config_t, records, records_fields),
    CYAML_FIELD_MAPPING("simulation", OPT, sw_config_t, simulation, simulation_fields),
    CYAML_FIELD_MAPPING("environment", OPT, sw_config_t, environment, environment_fields),
    CYAML_FIELD_SEQUENCE("trains", CYAML_FLAG_POINTER | OPT, sw_config_t, trains, &train_schema, 1,
                         MAX_SHARES),
    CYAML_FIELD_SEQUENCE("dialects", CYAML_FLAG_POINTER | OPT, sw_config_t, dialects, &dialect_schema, 1,
                         MAX_SHARES),
    CYAML_FIELD_MAPPING("assessment", OPT, sw_config_t, assessment, assessment_fields),
    CYAML_FIELD_MAPPING("fatigue", OPT, sw_config_t, fatigue, fatigue_fields),
    CYAML_FIELD_MAPPING("weighing", OPT, sw_config_t, weighing, weighing_fields),
    CYAML_FIELD_MAPPING("notify", OPT, sw_config_t, notify, notify_fields),
    CYAML_FIELD_MAPPING("health", OPT, sw_config_t, health, health_fields),
    CYAML_FIELD_END};
const cyaml_schema_field_t *const config_top_fields = top_fields;

static const cyaml_schema_value_t top_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, sw_config_t, top_fields)};

/* ---- libcyaml diagnostics ---- */

typedef struct log_buf {
  char text[8192];
  size_t len;
} log_buf_t;

static void capture_log(cyaml_log_t level, void *data, const char *fmt, va_list args) {
  if (level < CYAML_LOG_ERROR) return;
  log_buf_t *b = data;
  if (b->len + 1 >= sizeof b->text) return;
  int n = vsnprintf(b->text + b->len, sizeof b->text - b->len, fmt, args);
  if (n > 0) b->len += (size_t)n < sizeof b->text - b->len ? (size_t)n : sizeof b->text - b->len - 1;
}

/* What a field expects, for messages (English: translated by sw_msg where it is
 * used); keyed by the field's own name. */
static const char *expectation(const char *field) {
  static const struct {
    const char *key, *what;
  } t[] = {
      {"length_m", SW_N_("a length in metres, > 0")},
      {"span_m", SW_N_("a calculation span in metres, > 0")},
      {"x_m", SW_N_("a position in metres from the fixed bearing")},
      {"width_m", SW_N_("a width in metres, > 0")},
      {"thickness_m", SW_N_("a thickness in metres, > 0")},
      {"z_m", SW_N_("a height in metres above the soffit")},
      {"E_Pa", SW_N_("a Young's modulus in Pa, > 0")},
      {"mass_kg_m", SW_N_("a mass per metre in kg/m, > 0")},
      {"damping_ratio", SW_N_("a damping ratio in [0, 1)")},
      {"stiffness_factor", SW_N_("a factor on EI, > 0")},
      {"alpha", SW_N_("a modulus reduction in [0, 0.95]")},
      {"span", SW_N_("a span number (1, 2, ...)")},
      {"gauge_m", SW_N_("a gauge length in metres, > 0")},
      {"modes", SW_N_("a whole number of modes, >= 1")},
      {"share", SW_N_("a share >= 0")},
      {"timeout_s", SW_N_("a time in seconds, > 0")},
      {"N_ref", SW_N_("a number of cycles, > 0")},
      {"delta_sigma_ref_MPa", SW_N_("a stress range in MPa, > 0")},
      {"m1", SW_N_("a slope from 1 to 50")},
      {"m2", SW_N_("a slope from 1 to 50")},
      {"N_knee", SW_N_("a number of cycles, > 0")},
      {"N_cutoff", SW_N_("a number of cycles beyond N_ref and N_knee")},
      {"gamma_M", SW_N_("a partial factor")},
      {"gamma_F", SW_N_("a partial factor")},
      {"traffic_growth", SW_N_("a yearly growth in (-0.5, 1), 0.02 for 2 %")},
      {"trains_per_day", SW_N_("a number of trains a day, >= 0")},
      {"damage_before", SW_N_("a Miner's sum in [0, 1)")},
      {"damage_watch", SW_N_("a Miner's sum in (0, 1]")},
      {"life_watch_years", SW_N_("a remaining life in years, > 0")},
      {"life_cap_years", SW_N_("a life in years, at least life_watch_years")},
      {"gate_noise", SW_N_("a number of noise levels, >= 0")},
  };
  for (size_t i = 0; i < sizeof t / sizeof t[0]; i++)
    if (strcmp(t[i].key, field) == 0) return t[i].what;
  return NULL;
}

/* Walks the schema along a dotted path ("bridge.spans[2]") to the mapping schema
 * there, to list valid keys or enum names. */
static const cyaml_schema_value_t *schema_at(const cyaml_schema_value_t *root, const char *path) {
  const cyaml_schema_value_t *v = root;
  const char *p = path;
  while (*p && v) {
    if (*p == '.') p++;
    if (*p == '[') {
      const char *e = strchr(p, ']');
      if (!e || v->type != CYAML_SEQUENCE) return NULL;
      v = v->sequence.entry;
      p = e + 1;
      continue;
    }
    size_t n = strcspn(p, ".[");
    if (v->type != CYAML_MAPPING) return NULL;
    const cyaml_schema_field_t *f = v->mapping.fields;
    for (; f->key; f++)
      if (strlen(f->key) == n && strncmp(f->key, p, n) == 0) break;
    if (!f->key) return NULL;
    v = &f->value;
    p += n;
  }
  return v;
}

static void list_keys(const cyaml_schema_value_t *v, char *out, size_t n) {
  out[0] = '\0';
  if (!v || v->type != CYAML_MAPPING) return;
  size_t len = 0;
  for (const cyaml_schema_field_t *f = v->mapping.fields; f->key; f++) {
    int w = snprintf(out + len, n - len, "%s%s", len ? ", " : "", f->key);
    if (w < 0 || (size_t)w >= n - len) break;
    len += (size_t)w;
  }
}

static void list_enum(const cyaml_schema_value_t *v, char *out, size_t n) {
  out[0] = '\0';
  if (!v || v->type != CYAML_ENUM) return;
  size_t len = 0;
  for (uint32_t i = 0; i < v->enumeration.count; i++) {
    int w = snprintf(out + len, n - len, "%s%s", len ? ", " : "", v->enumeration.strings[i].str);
    if (w < 0 || (size_t)w >= n - len) break;
    len += (size_t)w;
  }
}

static int starts_with(const char *s, const char *prefix) {
  size_t n = strlen(prefix);
  return strlen(s) >= n && memcmp(s, prefix, n) == 0;
}

/* Turns libcyaml's log (problem line, then a backtrace innermost first, each
 * "in mapping field 'k' (line: L, column: C)" or "in sequence entry 'n' (...)")
 * into one located message. */
static sw_status_t cyaml_diagnose(sw_ctx_t *ctx, const cyaml_schema_value_t *root, const char *label,
                                  const log_buf_t *log, cyaml_err_t err, const sw_yaml_index_t *idx) {
  char problem[512] = "";
  struct {
    char name[128];
    int is_entry;
    size_t line, col;
  } bt[SW_YAML_MAX_DEPTH];
  size_t nbt = 0;
  const char *p = log->text;
  while (*p) {
    const char *eol = strchr(p, '\n');
    size_t n = eol ? (size_t)(eol - p) : strlen(p);
    char line[512];
    if (n >= sizeof line) n = sizeof line - 1;
    memcpy(line, p, n);
    line[n] = '\0';
    char nm[128];
    size_t l, c;
    if (sscanf(line, " in mapping field '%127[^']' (line: %zu, column: %zu)", nm, &l, &c) == 3 ||
        sscanf(line, " in sequence entry '%127[^']' (line: %zu, column: %zu)", nm, &l, &c) == 3) {
      if (nbt < SW_YAML_MAX_DEPTH) {
        snprintf(bt[nbt].name, sizeof bt[nbt].name, "%s", nm);
        bt[nbt].is_entry = strstr(line, "sequence entry") != NULL;
        bt[nbt].line = l;
        bt[nbt].col = c;
        nbt++;
      }
    } else if (!problem[0] && starts_with(line, "Load: ") && !strstr(line, "Backtrace")) {
      snprintf(problem, sizeof problem, "%s", line + 6);
    }
    p = eol ? eol + 1 : p + n;
  }

  static const char missing_prefix[] = "Missing required mapping field: ";
  static const char unknown_prefix[] = "Unexpected key: ";
  int missing = starts_with(problem, missing_prefix);
  int unknown = starts_with(problem, unknown_prefix);
  /* For a missing field the innermost backtrace line is the last key that was
   * read, not the mapping the field is missing from: skip it. */
  size_t first = (missing && nbt > 0 && !bt[0].is_entry) ? 1 : 0;
  char path[1024] = "";
  size_t plen = 0;
  for (size_t i = nbt; i-- > first;) {
    int w = bt[i].is_entry ? snprintf(path + plen, sizeof path - plen, "[%s]", bt[i].name)
                           : snprintf(path + plen, sizeof path - plen, "%s%s", plen ? "." : "", bt[i].name);
    if (w < 0 || (size_t)w >= sizeof path - plen) break;
    plen += (size_t)w;
  }
  size_t line = first < nbt ? bt[first].line : 0, col = first < nbt ? bt[first].col : 0;
  if (!line && !path[0]) {
    /* a problem of the document as a whole (not a mapping, no 'bridge'): libcyaml
     * gives no position, the index has the top-level node's */
    const sw_yaml_entry_t *doc = config_yaml_index_find(idx, "");
    if (doc) {
      line = doc->value.line;
      col = doc->value.column;
    }
  }
  char where[1200];
  if (line)
    snprintf(where, sizeof where, "%s:%zu:%zu: %s", label, line, col, path[0] ? path : sw_msg("(top)"));
  else
    snprintf(where, sizeof where, "%s: %s", label, path[0] ? path : sw_msg("(top level)"));

  char list[1024];
  if (missing) {
    const char *field = problem + strlen(missing_prefix);
    const char *exp = expectation(field);
    return exp ? sw_fail(ctx, SW_ECONFIG, "%s: missing required field '%s', expected %s", where, field,
                         sw_msg(exp))
               : sw_fail(ctx, SW_ECONFIG, "%s: missing required field '%s'", where, field);
  }
  if (unknown) {
    /* the backtrace ends at the mapping holding the unknown key; point at the key
     * itself, which the position index has, not at the start of that mapping */
    const char *key = problem + strlen(unknown_prefix);
    char kpath[sizeof path + 512]; /* the path and the key (at most 495 bytes of cyaml's message) */
    snprintf(kpath, sizeof kpath, "%s%s%s", path, path[0] ? "." : "", key);
    const sw_yaml_entry_t *ke = config_yaml_index_find(idx, kpath);
    if (ke)
      snprintf(where, sizeof where, "%s:%zu:%zu: %s", label, ke->key.line, ke->key.column,
               path[0] ? path : sw_msg("(top)"));
    list_keys(schema_at(root, path), list, sizeof list);
    return sw_fail(ctx, SW_ECONFIG, "%s: unknown key '%s', expected one of: %s", where, key,
                   list[0] ? list : sw_msg("(none)"));
  }
  static const char dup_prefix[] = "Mapping field already seen: ";
  if (starts_with(problem, dup_prefix)) {
    /* libcyaml names the repeated key in the path but gives the position of the node
     * read before it; every occurrence is in the index under that path, and the
     * repeat is the last of them in the text */
    const sw_yaml_entry_t *e = config_yaml_index_find(idx, path), *rep = e;
    if (e) {
      const sw_yaml_entry_t *begin = idx->entries, *end = idx->entries + idx->count;
      while (e > begin && strcmp(e[-1].path, path) == 0)
        e--;
      for (; e < end && strcmp(e->path, path) == 0; e++)
        if (e->key.line > rep->key.line || (e->key.line == rep->key.line && e->key.column > rep->key.column))
          rep = e;
      snprintf(where, sizeof where, "%s:%zu:%zu: %s", label, rep->key.line, rep->key.column, path);
    }
    return sw_fail(ctx, SW_ECONFIG, "%s: key '%s' appears twice in its mapping, expected each key once",
                   where, problem + strlen(dup_prefix));
  }
  const char *leaf = plen ? path : "";
  const char *dot = strrchr(leaf, '.');
  const char *field = dot ? dot + 1 : leaf;
  if (strstr(problem, "enumeration") || strstr(problem, "ENUM")) {
    list_enum(schema_at(root, path), list, sizeof list);
    return sw_fail(ctx, SW_ECONFIG, "%s: %s, expected one of: %s", where, problem, list);
  }
  const char *exp = expectation(field);
  if (starts_with(problem, "Invalid ")) {
    return sw_fail(ctx, SW_ECONFIG, "%s: wrong type (%s), expected %s", where, problem,
                   sw_msg(exp ? exp : "a value of the documented type"));
  }
  const char *what = problem[0] ? problem : cyaml_strerror(err);
  return exp ? sw_fail(ctx, SW_ECONFIG, "%s: %s, expected %s", where, what, sw_msg(exp))
             : sw_fail(ctx, SW_ECONFIG, "%s: %s", where, what);
}

sw_status_t config_check_numbers(sw_ctx_t *ctx, const cyaml_schema_value_t *root, const char *label,
                                 const sw_yaml_index_t *idx) {
  for (size_t i = 0; i < idx->count; i++) {
    const sw_yaml_entry_t *e = &idx->entries[i];
    if (!e->text) continue;
    const cyaml_schema_value_t *v = schema_at(root, e->path);
    if (!v || (v->type != CYAML_FLOAT && v->type != CYAML_INT && v->type != CYAML_UINT)) continue;
    const char *t = e->text, *dot = strrchr(e->path, '.');
    const char *exp = expectation(dot ? dot + 1 : e->path);
    int whole = v->type != CYAML_FLOAT, good;
    if (whole) {
      /* digits, with a sign where negative numbers are allowed at all */
      const char *d = t + (t[0] == '+' || (t[0] == '-' && v->type == CYAML_INT));
      good = d[0] && strspn(d, "0123456789") == strlen(d);
    } else {
      char *end = NULL;
      (void)strtod(t, &end);
      good = end != t && *end == '\0';
    }
    if (!good)
      return sw_fail(ctx, SW_ECONFIG, "%s:%zu:%zu: %s: wrong type ('%s' is not %s), expected %s", label,
                     e->value.line, e->value.column, e->path, t,
                     whole ? sw_msg("a whole number") : sw_msg("a number"),
                     exp     ? sw_msg(exp)
                     : whole ? sw_msg("a whole number")
                             : sw_msg("a number"));
  }
  return SW_OK;
}

/* Refuses a string longer than its field takes, located: libcyaml would quote the
 * whole value in its message and lose the field's path. */
static sw_status_t check_string_lengths(sw_ctx_t *ctx, const cyaml_schema_value_t *root, const char *label,
                                        const sw_yaml_index_t *idx) {
  for (size_t i = 0; i < idx->count; i++) {
    const sw_yaml_entry_t *e = &idx->entries[i];
    if (!e->text) continue;
    const cyaml_schema_value_t *v = schema_at(root, e->path);
    size_t n = strlen(e->text);
    if (v && v->type == CYAML_STRING && n > v->string.max)
      return sw_fail(ctx, SW_ECONFIG,
                     "%s:%zu:%zu: %s: '%.32s...' is %zu characters long, expected at most %u", label,
                     e->value.line, e->value.column, e->path, e->text, n, (unsigned)v->string.max);
  }
  return SW_OK;
}

static const cyaml_config_t *cyaml_cfg(log_buf_t *log, cyaml_config_t *c) {
  memset(c, 0, sizeof *c);
  c->log_fn = capture_log;
  c->log_ctx = log;
  c->mem_fn = cyaml_mem;
  c->log_level = CYAML_LOG_ERROR;
  c->flags = CYAML_CFG_NO_ALIAS;
  return c;
}

void sw_config_destroy(sw_config_t *cfg) {
  if (!cfg) return;
  free(cfg->source);
  cfg->source = NULL;
  log_buf_t log = {.len = 0};
  cyaml_config_t c;
  cyaml_free(cyaml_cfg(&log, &c), &top_schema, cfg, 0);
}

/* Indexes a YAML text (bounding depth and node count, refusing aliases, checking
 * string lengths against the schema) and loads it with libcyaml: *out, NULL for a
 * text with no document; idx stays for the caller's checks and is the caller's to
 * free. On an error (located SW_ECONFIG, SW_ENOMEM) nothing is left allocated. */
static sw_status_t schema_load(sw_ctx_t *ctx, const char *data, size_t len, const char *label,
                               const cyaml_schema_value_t *schema, void **out, sw_yaml_index_t *idx) {
  *out = NULL;
  sw_status_t st = config_yaml_index_build(ctx, data, len, label, idx);
  if (st != SW_OK) return st;
  st = check_string_lengths(ctx, schema, label, idx);
  if (st != SW_OK) {
    config_yaml_index_free(idx);
    return st;
  }
  log_buf_t log = {.len = 0};
  log.text[0] = '\0';
  cyaml_config_t c;
  cyaml_err_t err =
      cyaml_load_data((const uint8_t *)data, len, cyaml_cfg(&log, &c), schema, (cyaml_data_t **)out, NULL);
  if (err == CYAML_OK) return SW_OK;
  *out = NULL;
  st = err == CYAML_ERR_OOM ? sw_fail(ctx, SW_ENOMEM, "%s: out of memory", label)
                            : cyaml_diagnose(ctx, schema, label, &log, err, idx);
  config_yaml_index_free(idx);
  return st;
}

sw_status_t sw_config_load_string(sw_ctx_t *ctx, const char *yaml, size_t len, const char *label,
                                  sw_config_t **out) {
  *out = NULL;
  if (memchr(yaml, '\0', len))
    return sw_fail(ctx, SW_ECONFIG, "%s: contains a NUL byte, expected a YAML text file", label);
  /* Index first: it bounds depth, node count and refuses aliases before libcyaml
   * builds anything. */
  sw_yaml_index_t idx;
  sw_config_t *cfg = NULL;
  sw_status_t st = schema_load(ctx, yaml, len, label, &top_schema, (void **)&cfg, &idx);
  if (st != SW_OK) return st;
  if (!cfg) {
    /* only comments or blank lines: libcyaml loads no document and reports success */
    config_yaml_index_free(&idx);
    return sw_fail(ctx, SW_ECONFIG,
                   "%s:1:1: no YAML document, expected a configuration with a 'bridge' section", label);
  }
  cfg->source = sw_strdup(ctx, label);
  if (!cfg->source) st = SW_ENOMEM;
  if (st == SW_OK) st = config_check_numbers(ctx, &top_schema, label, &idx);
  if (st == SW_OK) st = config_validate(ctx, cfg, &idx);
  config_yaml_index_free(&idx);
  if (st != SW_OK) {
    sw_config_destroy(cfg);
    return st;
  }
  *out = cfg;
  return SW_OK;
}

/* Largest configuration file read; real ones are a few kB. */
#define MAX_CONFIG_BYTES (64u << 20)

/* Reads a YAML file (what: "configuration", "line file") into a buffer of its own. */
static sw_status_t read_yaml_file(sw_ctx_t *ctx, const char *path, const char *what, char **out,
                                  size_t *out_len) {
  *out = NULL;
  *out_len = 0;
  FILE *f = fopen(path, "rb");
  if (!f) return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open %s: %s", path, what, strerror(errno));
  size_t cap = 1 << 16, len = 0;
  char *buf = sw_calloc(ctx, cap, 1);
  sw_status_t st = buf ? SW_OK : SW_ENOMEM;
  while (st == SW_OK) {
    if (len == cap) {
      if (cap >= MAX_CONFIG_BYTES) {
        st = sw_fail(ctx, SW_ECONFIG, "%s: larger than %u MiB, expected a %s%s", path, MAX_CONFIG_BYTES >> 20,
                     what, strstr(what, "file") ? "" : " file");
        break;
      }
      char *nb = sw_realloc(ctx, buf, cap * 2, 1);
      if (!nb) {
        st = SW_ENOMEM;
        break;
      }
      buf = nb;
      cap *= 2;
    }
    size_t n = fread(buf + len, 1, cap - len, f);
    len += n;
    if (n == 0) {
      if (ferror(f)) st = sw_fail(ctx, SW_ENOINPUT, "%s: read error: %s", path, strerror(errno));
      break;
    }
  }
  fclose(f);
  if (st != SW_OK) {
    free(buf);
    return st;
  }
  *out = buf;
  *out_len = len;
  return SW_OK;
}

sw_status_t sw_config_load_file(sw_ctx_t *ctx, const char *path, sw_config_t **out) {
  *out = NULL;
  char *buf;
  size_t len;
  sw_status_t st = read_yaml_file(ctx, path, "configuration", &buf, &len);
  if (st == SW_OK) {
    if (len == 0)
      st = sw_fail(ctx, SW_ECONFIG, "%s:1:1: empty file, expected a configuration with a 'bridge' section",
                   path);
    else
      st = sw_config_load_string(ctx, buf, len, path, out);
  }
  free(buf);
  return st;
}

static const char *const preset_names[] = {SW_CONFIG_DEFAULT_PRESET, NULL};

const char *const *sw_config_presets(void) { return preset_names; }

sw_status_t sw_config_load_preset(sw_ctx_t *ctx, const char *name, sw_config_t **out) {
  *out = NULL;
  char asset[256], label[300];
  snprintf(asset, sizeof asset, "presets/%s.yaml", name);
  const sw_asset_t *a = sw_asset_find(asset);
  if (!a) return sw_fail(ctx, SW_ECONFIG, "unknown preset '%s', expected one of: %s", name, preset_names[0]);
  snprintf(label, sizeof label, "preset %s (assets/%s)", name, asset);
  return sw_config_load_string(ctx, (const char *)a->data, a->size, label, out);
}

bool sw_config_span_sensed(const sw_config_t *cfg, unsigned span) {
  for (unsigned k = 0; k < cfg->sensors_count; k++)
    if (cfg->sensors[k].span == span && cfg->sensors[k].kind == SW_CFG_KIND_STRAIN) return true;
  return false;
}

double sw_config_span_stiffness_factor(const sw_config_t *cfg, unsigned i) {
  const sw_cfg_span_t *s = &cfg->bridge.spans[i];
  return s->has_stiffness_factor ? s->stiffness_factor : cfg->bridge.section.stiffness_factor;
}

double sw_config_span_mass(const sw_config_t *cfg, unsigned i) {
  const sw_cfg_span_t *s = &cfg->bridge.spans[i];
  return s->has_mass ? s->mass_kg_m : cfg->bridge.section.mass_kg_m;
}

double sw_config_span_damping(const sw_config_t *cfg, unsigned i) {
  const sw_cfg_span_t *s = &cfg->bridge.spans[i];
  return s->has_damping ? s->damping_ratio : cfg->bridge.section.damping_ratio;
}

void sw_train_library_destroy(sw_train_library_t *lib) {
  if (!lib) return;
  log_buf_t log = {.len = 0};
  cyaml_config_t c;
  cyaml_free(cyaml_cfg(&log, &c), &library_schema, lib, 0);
}

sw_status_t sw_train_library_load(sw_ctx_t *ctx, sw_train_library_t **out) {
  *out = NULL;
  static const char name[] = "trains/library.yaml";
  const sw_asset_t *a = sw_asset_find(name);
  if (!a) return sw_fail(ctx, SW_ESOFTWARE, "built-in asset %s missing", name);
  const char *label = "assets/trains/library.yaml";
  sw_yaml_index_t idx;
  sw_train_library_t *lib = NULL;
  sw_status_t st =
      schema_load(ctx, (const char *)a->data, a->size, label, &library_schema, (void **)&lib, &idx);
  if (st != SW_OK) return st;
  st = config_train_library_validate(ctx, lib, &idx, label);
  config_yaml_index_free(&idx);
  if (st != SW_OK) {
    sw_train_library_destroy(lib);
    return st;
  }
  *out = lib;
  return SW_OK;
}

/* ---- design codes ---- */

static const cyaml_schema_field_t power_fields[] = {
    CYAML_FIELD_FLOAT("a", REQ, sw_cfg_power_law_t, a), CYAML_FIELD_FLOAT("b", REQ, sw_cfg_power_law_t, b),
    CYAML_FIELD_FLOAT("min_span_m", OPT, sw_cfg_power_law_t, min_span_m),
    CYAML_FIELD_FLOAT("max_span_m", OPT, sw_cfg_power_law_t, max_span_m), CYAML_FIELD_END};

static const cyaml_schema_field_t code_fields[] = {
    STR("id", REQ, sw_cfg_code_t, id),
    CYAML_FIELD_STRING_PTR("name", REQ | CYAML_FLAG_POINTER, sw_cfg_code_t, name, 0, 1024),
    CYAML_FIELD_STRING_PTR("source", REQ | CYAML_FLAG_POINTER, sw_cfg_code_t, source, 0, 4096),
    CYAML_FIELD_MAPPING_PTR("frequency", OPT | CYAML_FLAG_POINTER, sw_cfg_code_t, frequency, power_fields),
    CYAML_FIELD_MAPPING_PTR("frequency_short", OPT | CYAML_FLAG_POINTER, sw_cfg_code_t, frequency_short,
                            power_fields),
    CYAML_FIELD_MAPPING_PTR("frequency_upper", OPT | CYAML_FLAG_POINTER, sw_cfg_code_t, frequency_upper,
                            power_fields),
    CYAML_FIELD_FLOAT("deflection_ratio", OPT, sw_cfg_code_t, deflection_ratio),
    CYAML_FIELD_BOOL("informative", OPT, sw_cfg_code_t, informative),
    CYAML_FIELD_END};
static const cyaml_schema_value_t code_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, sw_cfg_code_t, code_fields)};

static const cyaml_schema_field_t code_table_fields[] = {
    CYAML_FIELD_SEQUENCE("codes", CYAML_FLAG_POINTER, sw_code_table_t, codes, &code_schema, 1, 1000),
    CYAML_FIELD_END};
static const cyaml_schema_value_t code_table_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, sw_code_table_t, code_table_fields)};

/* Frees a data table loaded by table_load with its schema. */
static void table_free(const cyaml_schema_value_t *schema, void *t) {
  if (!t) return;
  log_buf_t log = {.len = 0};
  cyaml_config_t c;
  cyaml_free(cyaml_cfg(&log, &c), schema, t, 0);
}

void sw_code_table_destroy(sw_code_table_t *t) { table_free(&code_table_schema, t); }

/* The text of a data table: the file at path (at most 64 KiB; *buf the caller's to
 * free), or the built-in asset when path is NULL. what names it in messages. */
static sw_status_t table_text(sw_ctx_t *ctx, const char *path, const char *asset, const char *what,
                              char **buf, const char **data, size_t *len) {
  *buf = NULL;
  if (!path) {
    const sw_asset_t *a = sw_asset_find(asset);
    if (!a) return sw_fail(ctx, SW_ESOFTWARE, "built-in %s missing", what);
    *data = (const char *)a->data;
    *len = a->size;
    return SW_OK;
  }
  FILE *f = fopen(path, "rb");
  if (!f) return sw_fail(ctx, SW_ENOINPUT, "%s: cannot open %s: %s", path, what, strerror(errno));
  size_t cap = 1 << 16;
  *buf = sw_calloc(ctx, cap + 1, 1);
  if (!*buf) {
    fclose(f);
    return SW_ENOMEM;
  }
  *len = fread(*buf, 1, cap, f);
  int more = fgetc(f) != EOF;
  fclose(f);
  if (more) {
    free(*buf);
    *buf = NULL;
    return sw_fail(ctx, SW_ECONFIG, "%s: larger than 64 KiB, expected a table of %s", path, what);
  }
  *data = *buf;
  return SW_OK;
}

/* A data table of the given schema from path or the asset, into *out (NULL: an
 * empty document, refused). */
static sw_status_t table_load(sw_ctx_t *ctx, const char *path, const char *asset, const char *what,
                              const cyaml_schema_value_t *schema, void **out) {
  *out = NULL;
  char *buf = NULL;
  size_t len = 0;
  const char *data = NULL, *label = path ? path : asset;
  sw_status_t st = table_text(ctx, path, asset, what, &buf, &data, &len);
  if (st != SW_OK) return st;
  sw_yaml_index_t idx;
  st = schema_load(ctx, data, len, label, schema, out, &idx);
  free(buf);
  if (st != SW_OK) return st;
  config_yaml_index_free(&idx);
  if (!*out) return sw_fail(ctx, SW_ECONFIG, "%s:1:1: no YAML document, expected a table of %s", label, what);
  return SW_OK;
}

sw_status_t sw_code_table_load(sw_ctx_t *ctx, const char *path, sw_code_table_t **out) {
  *out = NULL;
  const char *label = path ? path : "assets/codes/design-codes.yaml";
  sw_code_table_t *t = NULL;
  sw_status_t st =
      table_load(ctx, path, "codes/design-codes.yaml", "design codes", &code_table_schema, (void **)&t);
  if (st != SW_OK) return st;
  for (unsigned i = 0; i < t->codes_count; i++) {
    const sw_cfg_code_t *k = &t->codes[i];
    const sw_cfg_power_law_t *pl[3] = {k->frequency, k->frequency_short, k->frequency_upper};
    int bad = !(k->deflection_ratio >= 0) || (k->deflection_ratio > 0 && k->deflection_ratio < 10);
    for (int q = 0; q < 3; q++)
      if (pl[q] && (!(pl[q]->a > 0) || !isfinite(pl[q]->b) || pl[q]->min_span_m < 0 ||
                    pl[q]->max_span_m < pl[q]->min_span_m))
        bad = 1;
    if (!k->frequency && !k->frequency_upper && !(k->deflection_ratio > 0)) bad = 1;
    if (bad) {
      st = sw_fail(
          ctx, SW_ECONFIG,
          "%s: code %s: expected a frequency rule {a > 0, b} and/or a deflection_ratio of at least 10", label,
          k->id);
      sw_code_table_destroy(t);
      return st;
    }
  }
  *out = t;
  return SW_OK;
}

/* ---- S-N curves ---- */

static const cyaml_schema_field_t sn_table_fields[] = {CYAML_FIELD_SEQUENCE("curves", CYAML_FLAG_POINTER,
                                                                            sw_sn_table_t, curves,
                                                                            &sn_curve_schema, 1, MAX_CURVES),
                                                       CYAML_FIELD_END};
static const cyaml_schema_value_t sn_table_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, sw_sn_table_t, sn_table_fields)};

void sw_sn_table_destroy(sw_sn_table_t *t) { table_free(&sn_table_schema, t); }

const char *sw_sn_curve_check(const sw_cfg_sn_curve_t *c) {
  if (!(c->N_ref > 0 && isfinite(c->N_ref))) return "N_ref, expected a number of cycles > 0";
  if (!(c->delta_sigma_ref_MPa > 0 && isfinite(c->delta_sigma_ref_MPa)))
    return "delta_sigma_ref_MPa, expected a stress range > 0";
  if (!(c->m1 >= 1 && c->m1 <= 50)) return "m1, expected a slope from 1 to 50";
  if (c->N_knee != 0 && !(c->N_knee > 0 && isfinite(c->N_knee)))
    return "N_knee, expected a number of cycles > 0";
  if (c->N_knee > 0 && !(c->m2 >= 1 && c->m2 <= 50)) return "N_knee without m2 from 1 to 50, expected both";
  if (c->N_knee == 0 && c->m2 != 0) return "m2 without N_knee, expected both (or neither: one slope)";
  if (c->N_cutoff != 0 && !(c->N_cutoff > fmax(c->N_ref, c->N_knee) && isfinite(c->N_cutoff)))
    return "N_cutoff, expected a number of cycles beyond N_ref and N_knee";
  if (!(c->gamma_M >= 1 && c->gamma_M <= 10) || !(c->gamma_F >= 1 && c->gamma_F <= 10))
    return "gamma_M and gamma_F, expected partial factors from 1 to 10 (absent: 1)";
  return NULL;
}

sw_status_t sw_sn_table_load(sw_ctx_t *ctx, const char *path, sw_sn_table_t **out) {
  *out = NULL;
  const char *label = path ? path : "assets/codes/fatigue-sn.yaml";
  sw_sn_table_t *t = NULL;
  sw_status_t st =
      table_load(ctx, path, "codes/fatigue-sn.yaml", "S-N curves", &sn_table_schema, (void **)&t);
  if (st != SW_OK) return st;
  for (unsigned i = 0; i < t->curves_count; i++) {
    sw_cfg_sn_curve_t *c = &t->curves[i];
    if (c->gamma_M == 0) c->gamma_M = 1;
    if (c->gamma_F == 0) c->gamma_F = 1;
    const char *why = sw_sn_curve_check(c);
    for (unsigned k = 0; !why && k < i; k++)
      if (strcmp(t->curves[k].id, c->id) == 0) why = "id given twice, expected each curve once";
    if (why) {
      st = sw_fail(ctx, SW_ECONFIG, "%s: curve %s: %s", label, c->id, why);
      sw_sn_table_destroy(t);
      return st;
    }
  }
  *out = t;
  return SW_OK;
}

/* ---- line files ---- */

static const cyaml_schema_field_t line_bridge_fields[] = {
    CYAML_FIELD_STRING_PTR("config", CYAML_FLAG_POINTER, sw_cfg_line_bridge_t, config, 0, 4000),
    STR("inbox", OPT, sw_cfg_line_bridge_t, inbox), CYAML_FIELD_END};
static const cyaml_schema_value_t line_bridge_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_DEFAULT, sw_cfg_line_bridge_t, line_bridge_fields)};
static const cyaml_schema_field_t line_fields[] = {
    STR("name", REQ, sw_cfg_line_t, name),
    CYAML_FIELD_SEQUENCE("bridges", CYAML_FLAG_POINTER, sw_cfg_line_t, bridges, &line_bridge_schema, 1,
                         SW_LINE_MAX_BRIDGES),
    CYAML_FIELD_END};
typedef struct line_top {
  sw_cfg_line_t line;
} line_top_t;
static const cyaml_schema_field_t line_top_fields[] = {
    CYAML_FIELD_MAPPING("line", REQ, line_top_t, line, line_fields), CYAML_FIELD_END};
static const cyaml_schema_value_t line_top_schema = {
    CYAML_VALUE_MAPPING(CYAML_FLAG_POINTER, line_top_t, line_top_fields)};

void sw_line_destroy(sw_line_t *line) {
  if (!line) return;
  for (unsigned i = 0; line->file && i < line->file->bridges_count; i++) {
    if (line->cfg) sw_config_destroy(line->cfg[i]);
    if (line->config_path) free(line->config_path[i]);
  }
  free(line->cfg);
  free(line->config_path);
  free(line->units);
  free(line->source);
  if (line->file) {
    log_buf_t log = {.len = 0};
    cyaml_config_t c;
    cyaml_free(cyaml_cfg(&log, &c), &line_top_schema, line->file, 0); /* file is the top's first member */
  }
  free(line);
}

sw_status_t sw_line_load_file(sw_ctx_t *ctx, const char *path, sw_line_t **out) {
  *out = NULL;
  char *buf;
  size_t len;
  sw_status_t st = read_yaml_file(ctx, path, "line file", &buf, &len);
  if (st) return st;
  if (len == 0 || memchr(buf, '\0', len)) {
    free(buf);
    return sw_fail(ctx, SW_ECONFIG, "%s:1:1: %s, expected a line file with a 'line' section", path,
                   len ? sw_msg("contains a NUL byte") : sw_msg("empty file"));
  }
  sw_yaml_index_t idx;
  line_top_t *top = NULL;
  st = schema_load(ctx, buf, len, path, &line_top_schema, (void **)&top, &idx);
  free(buf);
  if (st) return st;
  log_buf_t log = {.len = 0};
  cyaml_config_t c;
  if (!top) {
    config_yaml_index_free(&idx);
    return sw_fail(ctx, SW_ECONFIG, "%s:1:1: no YAML document, expected a 'line' section", path);
  }
  sw_line_t *line = sw_calloc(ctx, 1, sizeof *line);
  if (!line) {
    cyaml_free(cyaml_cfg(&log, &c), &line_top_schema, top, 0);
    config_yaml_index_free(&idx);
    return SW_ENOMEM;
  }
  line->file = &top->line;
  st = config_line_validate(ctx, line->file, &idx, path);
  unsigned nb = line->file->bridges_count;
  line->source = sw_strdup(ctx, path);
  line->config_path = sw_calloc(ctx, nb, sizeof *line->config_path);
  line->cfg = sw_calloc(ctx, nb, sizeof *line->cfg);
  if (st == SW_OK && (!line->source || !line->config_path || !line->cfg)) st = SW_ENOMEM;
  /* configurations are relative to the line file's folder */
  const char *slash = strrchr(path, '/');
  int dir_len = slash ? (int)(slash - path) : 0;
  size_t n_units = 0;
  for (unsigned i = 0; st == SW_OK && i < nb; i++) {
    const char *cp = line->file->bridges[i].config;
    size_t need = strlen(cp) + (size_t)dir_len + 2;
    line->config_path[i] = sw_calloc(ctx, need, 1);
    if (!line->config_path[i]) {
      st = SW_ENOMEM;
      break;
    }
    if (cp[0] == '/' || !slash)
      snprintf(line->config_path[i], need, "%s", cp);
    else
      snprintf(line->config_path[i], need, "%.*s/%s", dir_len, path, cp);
    sw_ctx_t cctx;
    sw_ctx_init(&cctx);
    st = sw_config_load_file(&cctx, line->config_path[i], &line->cfg[i]);
    if (st) {
      char where[128];
      snprintf(where, sizeof where, "line.bridges[%u].config", i + 1);
      const sw_yaml_entry_t *e = config_yaml_index_find(&idx, where);
      st = sw_fail(ctx, st, "%s:%zu:%zu: bridge %u: %s", path, e ? e->value.line : 0, e ? e->value.column : 0,
                   i + 1, cctx.msg);
      break;
    }
    for (unsigned k = 0; k < i; k++)
      if (strcmp(line->cfg[k]->bridge.name, line->cfg[i]->bridge.name) == 0) {
        char where[128];
        snprintf(where, sizeof where, "line.bridges[%u].config", i + 1);
        const sw_yaml_entry_t *e = config_yaml_index_find(&idx, where);
        st = sw_fail(ctx, SW_ECONFIG,
                     "%s:%zu:%zu: bridge '%s' is in the line twice (bridges %u and %u), expected "
                     "every bridge name once",
                     path, e ? e->value.line : 0, e ? e->value.column : 0, line->cfg[i]->bridge.name, k + 1,
                     i + 1);
        break;
      }
    n_units += line->cfg[i] ? line->cfg[i]->bridge.spans_count : 0;
  }
  config_yaml_index_free(&idx);
  if (st == SW_OK) {
    line->units = sw_calloc(ctx, n_units ? n_units : 1, sizeof *line->units);
    if (!line->units) st = SW_ENOMEM;
  }
  /* the units: spans with sensors (a span without is never assessed) */
  for (unsigned i = 0; st == SW_OK && i < nb; i++) {
    const sw_config_t *cfg = line->cfg[i];
    for (unsigned s = 1; s <= cfg->bridge.spans_count; s++)
      if (sw_config_span_sensed(cfg, s)) line->units[line->n_units++] = (sw_line_unit_t){i, s};
  }
  if (st == SW_OK && line->n_units == 0)
    st = sw_fail(ctx, SW_ECONFIG, "%s: no bridge of line '%s' has a span with sensors, expected at least one",
                 path, line->file->name);
  if (st) {
    sw_line_destroy(line);
    return st;
  }
  *out = line;
  return SW_OK;
}
