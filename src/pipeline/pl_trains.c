/* trains learn: a custom train for the configuration's trains: list from a passage
 * whose train was in no library, its axles, vehicles and static axle loads measured
 * from the strain at ingest. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pipeline-private.h"

void sw_trains_learn_options_init(sw_trains_learn_options_t *o) { memset(o, 0, sizeof *o); }

/* The rule of the configuration's train names (config/validate.c): letters, digits,
 * '_', '-', '.', a letter or digit first, at most 32 characters; and not the name the
 * feature extraction gives a train it measured. */
static sw_status_t check_name(sw_ctx_t *ctx, const char *name) {
  size_t n = name ? strlen(name) : 0;
  if (n == 0) return sw_fail(ctx, SW_EUSAGE, "--name: empty, expected a train name");
  if (n > SW_TRAINS_LEARN_MAX_NAME)
    return sw_fail(ctx, SW_EUSAGE, "--name '%.40s': %zu characters, expected at most %d", name, n,
                   SW_TRAINS_LEARN_MAX_NAME);
  if (!isalnum((unsigned char)name[0]))
    return sw_fail(ctx, SW_EUSAGE, "--name '%s': expected a letter or digit first", name);
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)name[i];
    if (!(isalnum(c) || c == '_' || c == '-' || c == '.'))
      return sw_fail(ctx, SW_EUSAGE,
                     "--name '%s': the character '%c', expected letters, digits, '_', '-' or '.'", name,
                     isprint(c) ? c : '?');
  }
  if (strcmp(name, SW_TRAIN_UNKNOWN) == 0)
    return sw_fail(ctx, SW_EUSAGE, "--name '%s': the name of every train in no library; choose another",
                   name);
  return SW_OK;
}

/* The one passage of the options: by id, on o->span when given. */
static sw_status_t pick_passage(sw_ctx_t *ctx, const sw_trains_learn_options_t *o, sw_passage_features_t **p,
                                size_t n, const sw_passage_features_t **out) {
  *out = NULL;
  char spans[256] = "";
  size_t k = 0, hits = 0;
  for (size_t i = 0; i < n; i++) {
    if (!o->span || p[i]->span == o->span) {
      *out = p[i];
      hits++;
    }
    if (k < sizeof spans - 24)
      k += (size_t)snprintf(spans + k, sizeof spans - k, "%s %s span %u", i ? "," : "", p[i]->bridge,
                            p[i]->span);
  }
  if (n == 0) return sw_fail(ctx, SW_EDATA, "%s: no passage '%s' in the archive", o->archive, o->passage);
  if (hits == 0)
    return sw_fail(ctx, SW_EDATA, "%s: passage '%s' is not archived for span %u (it is for%s)", o->archive,
                   o->passage, o->span, spans);
  if (hits > 1)
    return sw_fail(ctx, SW_EUSAGE, "%s: passage '%s' is archived for%s; choose one with --span", o->archive,
                   o->passage, spans);
  return SW_OK;
}

/* What a passage must have to become a train: a measured layout (train
 * SW_TRAIN_UNKNOWN, vehicles numbered 0, 1, ... along the axles, each with an axle)
 * and a measured load on every axle. */
static sw_status_t check_measured(sw_ctx_t *ctx, const sw_passage_features_t *f) {
  const char *pid = f->passage;
  if (f->train[0] == '\0')
    return sw_fail(
        ctx, SW_EDATA,
        "passage %s (span %u): its train was not identified and its axles not measured; nothing to "
        "learn",
        pid, f->span);
  if (strcmp(f->train, SW_TRAIN_UNKNOWN) != 0)
    return sw_fail(
        ctx, SW_EDATA,
        "passage %s (span %u) is of the known train %s (identified by its %s), not a measured one; "
        "its train is in the library already",
        pid, f->span, f->train, f->method[0] ? f->method : "signature");
  if (f->n_axles == 0 || f->n_axles > SW_MAX_AXLES || f->n_vehicles == 0)
    return sw_fail(ctx, SW_EDATA, "passage %s (span %u): no measured layout (%u axles, %u vehicles)", pid,
                   f->span, f->n_axles, f->n_vehicles);
  unsigned missing = 0, first_missing = 0;
  for (unsigned k = 0; k < f->n_axles; k++) {
    unsigned v = f->axle_vehicle[k], prev = k ? f->axle_vehicle[k - 1] : 0;
    if (!isfinite(f->axle_m[k]) || (k && !(f->axle_m[k] > f->axle_m[k - 1])) || v >= f->n_vehicles ||
        (k == 0 && v != 0) || (k && v != prev && v != prev + 1))
      return sw_fail(
          ctx, SW_EDATA,
          "passage %s (span %u): the measured layout is not a train (axle %u at %g m on vehicle %u of "
          "%u)",
          pid, f->span, k + 1, f->axle_m[k], v + 1, f->n_vehicles);
    if (!(isfinite(f->axle_load_N[k]) && f->axle_load_N[k] > 0) && missing++ == 0) first_missing = k;
  }
  if (f->axle_vehicle[f->n_axles - 1] + 1u != f->n_vehicles)
    return sw_fail(ctx, SW_EDATA, "passage %s (span %u): %u vehicles measured, but the axles are on %u", pid,
                   f->span, f->n_vehicles, f->axle_vehicle[f->n_axles - 1] + 1u);
  if (missing == f->n_axles)
    return sw_fail(ctx, SW_EDATA,
                   "passage %s (span %u): its axle loads were not measured; a train needs them", pid,
                   f->span);
  if (missing)
    return sw_fail(ctx, SW_EDATA,
                   "passage %s (span %u): %u of its %u axle loads were not measured (the first: axle %u); a "
                   "train needs every one",
                   pid, f->span, missing, f->n_axles, first_missing + 1);
  return SW_OK;
}

/* Appends s to the YAML as a double-quoted scalar. */
static void yaml_quoted(FILE *y, const char *s) {
  fputc('"', y);
  for (; *s; s++) {
    unsigned char c = (unsigned char)*s;
    if (c == '"' || c == '\\')
      fprintf(y, "\\%c", c);
    else if (c < 0x20)
      fprintf(y, "\\x%02x", c);
    else
      fputc(c, y);
  }
  fputc('"', y);
}

sw_status_t sw_trains_learn_yaml(sw_ctx_t *ctx, const sw_passage_features_t *f, const char *name,
                                 char **yaml) {
  *yaml = NULL;
  sw_status_t st = check_name(ctx, name);
  if (st == SW_OK) st = check_measured(ctx, f);
  if (st) return st;
  /* positions in whole millimetres behind the first axle, so that the car lengths
   * and the positions in each car add up to them exactly */
  long long mm[SW_MAX_AXLES];
  for (unsigned k = 0; k < f->n_axles; k++)
    mm[k] = llround(1000 * (f->axle_m[k] - f->axle_m[0]));
  unsigned nv = f->n_vehicles;
  unsigned first[SW_MAX_AXLES], last[SW_MAX_AXLES];
  for (unsigned k = 0; k < f->n_axles; k++) {
    unsigned v = f->axle_vehicle[k];
    if (k == 0 || v != f->axle_vehicle[k - 1]) first[v] = k;
    last[v] = k;
  }
  /* car ends: halfway across the gap between neighbouring vehicles' axles; the two
   * outer ends as far beyond the outer axles as the half gap next to them (a train
   * of one vehicle: SW_TRAINS_LEARN_END_M) */
  long long front[SW_MAX_AXLES + 1];
  long long end_mm = llround(1000 * SW_TRAINS_LEARN_END_M);
  for (unsigned v = 1; v < nv; v++)
    front[v] = mm[last[v - 1]] + (mm[first[v]] - mm[last[v - 1]]) / 2;
  front[0] = nv > 1 ? mm[0] - (mm[first[1]] - mm[last[0]]) / 2 : mm[0] - end_mm;
  front[nv] =
      nv > 1 ? mm[f->n_axles - 1] + (mm[first[nv - 1]] - mm[last[nv - 2]]) / 2 : mm[f->n_axles - 1] + end_mm;

  char *buf = NULL;
  size_t len = 0;
  FILE *y = open_memstream(&buf, &len);
  if (!y) return sw_fail(ctx, SW_ENOMEM, "trains learn: out of memory");
  char source[512];
  char speed[64];
  if (isfinite(f->speed_u_mps))
    snprintf(speed, sizeof speed, "%.1f m/s (u %.1f m/s)", f->speed_mps, f->speed_u_mps);
  else
    snprintf(speed, sizeof speed, "%.1f m/s", f->speed_mps);
  snprintf(source, sizeof source,
           "measured by strainwatch %s from passage %s of bridge %s, span %u, at %s on %s (%s); car ends "
           "halfway between the vehicles' neighbouring axles",
           sw_version(), f->passage, f->bridge, f->span, speed, f->start_utc,
           f->method[0] ? f->method : "measured");
  fprintf(y,
          "# A train measured by strainwatch (trains learn): one car per measured vehicle, axle positions\n"
          "# from the car front (m), measured static axle loads (N). Append it to a configuration without\n"
          "# trains:, or copy the list item under its trains:.\n"
          "trains:\n"
          "  - name: %s\n"
          "    source: ",
          name);
  yaml_quoted(y, source);
  fputs("\n    cars:\n", y);
  for (unsigned v = 0; v < nv; v++) {
    fprintf(y, "      - {name: V%u, length_m: %.3f, axles_m: [", v + 1,
            (double)(front[v + 1] - front[v]) / 1000);
    for (unsigned k = first[v]; k <= last[v]; k++)
      fprintf(y, "%s%.3f", k > first[v] ? ", " : "", (double)(mm[k] - front[v]) / 1000);
    fputs("], axle_loads_N: [", y);
    for (unsigned k = first[v]; k <= last[v]; k++)
      fprintf(y, "%s%.0f", k > first[v] ? ", " : "", f->axle_load_N[k]);
    fputs("]}\n", y);
  }
  if (fclose(y) != 0 || !buf) {
    free(buf);
    return sw_fail(ctx, SW_ENOMEM, "trains learn: out of memory");
  }
  *yaml = buf;
  return SW_OK;
}

sw_status_t sw_pipeline_trains_learn(sw_ctx_t *ctx, const sw_trains_learn_options_t *o) {
  if (!o->archive || !o->passage || !o->name)
    return sw_fail(ctx, SW_EUSAGE, "trains learn: the archive, the passage and the name are required");
  sw_status_t st = check_name(ctx, o->name);
  if (st) return st;
  sw_archive_t *a = NULL;
  sw_passage_features_t **p = NULL;
  size_t n = 0;
  char *yaml = NULL;
  st = pl_archive_open_existing(ctx, o->archive, &a);
  if (st == SW_OK) st = sw_archive_find_passages(ctx, a, o->passage, &p, &n);
  const sw_passage_features_t *f = NULL;
  if (st == SW_OK) st = pick_passage(ctx, o, p, n, &f);
  if (st == SW_OK) st = sw_trains_learn_yaml(ctx, f, o->name, &yaml);
  if (st == SW_OK && o->output) {
    sw_file_tmp_t t = {0};
    st = sw_file_tmp_open(ctx, o->output, &t);
    if (st == SW_OK) {
      sw_file_tmp_write(&t, yaml, strlen(yaml));
      st = sw_file_tmp_commit(ctx, &t);
      sw_file_tmp_abort(&t);
    }
    if (st == SW_OK && o->out) fprintf(o->out, "%s\n", o->output);
  } else if (st == SW_OK && o->out) {
    if (fputs(yaml, o->out) == EOF || fflush(o->out) != 0)
      st = sw_fail(ctx, SW_EIO, "trains learn: cannot write the train");
  }
  if (st == SW_OK)
    sw_log(ctx, SW_LOG_INFO, "train %s: %u cars, %u axles, from passage %s of span %u", o->name,
           f->n_vehicles, f->n_axles, f->passage, f->span);
  free(yaml);
  sw_archive_free_passages(p, n);
  sw_archive_close(a);
  return st;
}
