/* strainwatch modes: frequencies, mode shapes and strain mode shapes per span. */
#include <getopt.h>
#include <jansson.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "sw_model.h"

/* Modes shown in the text table at the sensors; the JSON has all of them. */
#define TEXT_SHAPE_MODES 3

static json_t *array_of(const double *v, size_t n, size_t stride) {
  json_t *a = json_array();
  for (size_t i = 0; i < n; i++)
    json_array_append_new(a, json_real(v[i * stride]));
  return a;
}

static json_t *modes_json(const sw_bridge_model_t *m) {
  json_t *root = json_object();
  json_object_set_new(root, "bridge", json_string(m->name));
  json_object_set_new(root, "source", json_string(m->cfg->source));
  json_t *spans = json_array();
  for (size_t i = 0; i < m->n_spans; i++) {
    const sw_span_model_t *s = &m->spans[i];
    json_t *js = json_object();
    json_object_set_new(js, "span", json_integer(s->number));
    json_object_set_new(js, "span_m", json_real(s->span_m));
    json_object_set_new(js, "length_m", json_real(s->length_m));
    json_object_set_new(js, "fixed_bearing", json_string(s->fixed_at_start ? "start" : "end"));
    json_object_set_new(js, "frequencies_hz", array_of(s->freq_hz, s->n_modes, 1));
    json_object_set_new(js, "EI_Nm2", json_real(s->healthy.EI_Nm2));
    json_object_set_new(js, "stiffness_factor", json_real(s->stiffness_factor));
    json_object_set_new(js, "mass_kg_m", json_real(s->mass_kg_m));
    json_object_set_new(js, "damping_ratio", json_real(s->damping_ratio));
    json_object_set_new(js, "neutral_axis_m", json_real(s->healthy.z_na_m));
    json_object_set_new(js, "bottom_fibre_m", json_real(s->healthy.bottom_fibre_m));
    json_object_set_new(js, "elements", json_integer((json_int_t)s->n_elem));
    json_t *ids = json_array(), *xs = json_array();
    for (size_t j = 0; j < s->n_sensors; j++) {
      json_array_append_new(ids, json_string(s->sensors[j]->id));
      json_array_append_new(xs, json_real(s->sensors[j]->x_fixed_m));
    }
    json_object_set_new(js, "sensors", ids);
    json_object_set_new(js, "sensor_x_m", xs);
    json_t *modes = json_array();
    for (size_t r = 0; r < s->n_modes; r++) {
      json_t *jm = json_object();
      json_object_set_new(jm, "mode", json_integer((json_int_t)(r + 1)));
      json_object_set_new(jm, "frequency_hz", json_real(s->freq_hz[r]));
      json_object_set_new(jm, "shape_at_sensors_m", array_of(s->mode_disp + r, s->n_sensors, s->n_modes));
      json_object_set_new(jm, "strain_shape_at_sensors",
                          array_of(s->mode_strain + r, s->n_sensors, s->n_modes));
      json_array_append_new(modes, jm);
    }
    json_object_set_new(js, "modes", modes);
    json_object_set_new(js, "normalisation", json_string("mass: phi' M phi = 1 (kg^-1/2)"));
    json_array_append_new(spans, js);
  }
  json_object_set_new(root, "spans", spans);
  return root;
}

static double max_abs(const double *v, size_t n, size_t stride) {
  double m = 0;
  for (size_t i = 0; i < n; i++)
    m = fmax(m, fabs(v[i * stride]));
  return m > 0 ? m : 1;
}

static void modes_text(const sw_bridge_model_t *m, FILE *f) {
  fprintf(f, m->n_spans == 1 ? sw_msg("%s: %zu span (%s)\n") : sw_msg("%s: %zu spans (%s)\n"), m->name,
          m->n_spans, m->cfg->source);
  for (size_t i = 0; i < m->n_spans; i++) {
    const sw_span_model_t *s = &m->spans[i];
    fprintf(f,
            s->fixed_at_start
                ? sw_msg("\nspan %u: calculation span %.3f m, girder %.3f m, fixed bearing at the start\n")
                : sw_msg("\nspan %u: calculation span %.3f m, girder %.3f m, fixed bearing at the end\n"),
            s->number, s->span_m, s->length_m);
    fprintf(f, sw_msg("  EI %.4e N m^2 (stiffness factor %.4g), mass %.6g kg/m, damping %.3g %%\n"),
            s->healthy.EI_Nm2, s->stiffness_factor, s->mass_kg_m, 100 * s->damping_ratio);
    fprintf(f, sw_msg("  neutral axis %.4f m above the soffit (bottom fibre %.4f m), %zu elements\n"),
            s->healthy.z_na_m, s->healthy.bottom_fibre_m, s->n_elem);
    fputs(sw_msg("  mode  frequency (Hz)\n"), f);
    for (size_t r = 0; r < s->n_modes; r++)
      fprintf(f, "  %4zu  %12.4f\n", r + 1, s->freq_hz[r]);
    if (!s->n_sensors) continue;
    size_t nm = s->n_modes < TEXT_SHAPE_MODES ? s->n_modes : TEXT_SHAPE_MODES;
    fprintf(f, "%s\n  %-8s %8s", sw_msg("  mode shapes at the sensors, each scaled to a largest value of 1:"),
            sw_msg("sensor"), sw_msg("x (m)"));
    for (size_t r = 0; r < nm; r++)
      fprintf(f, "   phi%zu  ", r + 1);
    for (size_t r = 0; r < nm; r++)
      fprintf(f, "   eps%zu  ", r + 1);
    fputc('\n', f);
    for (size_t j = 0; j < s->n_sensors; j++) {
      fprintf(f, "  %-8s %8.3f", s->sensors[j]->id, s->sensors[j]->x_fixed_m);
      for (size_t r = 0; r < nm; r++)
        fprintf(f, " %8.4f ",
                s->mode_disp[j * s->n_modes + r] / max_abs(s->mode_disp + r, s->n_sensors, s->n_modes));
      for (size_t r = 0; r < nm; r++)
        fprintf(f, " %8.4f ",
                s->mode_strain[j * s->n_modes + r] / max_abs(s->mode_strain + r, s->n_sensors, s->n_modes));
      fputc('\n', f);
    }
  }
}

int cli_cmd_modes(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"config", required_argument, NULL, 'c'},
                                       {"json", no_argument, NULL, 'j'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL;
  int json = 0, c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'j': json = 1; break;
    case 'h':
      printf(sw_msg("usage: strainwatch modes [-c CONFIG] [--json]\n"
                    "       (-c is also --config)\n"
                    "Natural frequencies (Hz), mode shapes and strain mode shapes at the sensors, and the\n"
                    "section properties of every span. --json writes them as JSON on stdout.\n"));
      return 0;
    default: return cli_option_error(g, "modes", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "modes", argv[optind]);
  sw_config_t *cfg = NULL;
  sw_status_t st = cli_load_config(g, cfg_path, &cfg);
  if (st != SW_OK) return cli_fail(g, st);
  sw_bridge_model_t *m = NULL;
  st = sw_bridge_model_create(&g->ctx, cfg, NULL, 0, &m);
  if (st != SW_OK) {
    sw_config_destroy(cfg);
    return cli_fail(g, st);
  }
  if (json) {
    json_t *root = modes_json(m);
    json_dumpf(root, stdout, JSON_INDENT(2) | JSON_REAL_PRECISION(15));
    fputc('\n', stdout);
    json_decref(root);
  } else {
    modes_text(m, stdout);
  }
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
  if (fflush(stdout) != 0) return cli_fail(g, sw_fail(&g->ctx, SW_EIO, "cannot write to stdout"));
  return 0;
}
