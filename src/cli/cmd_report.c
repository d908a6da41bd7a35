/* strainwatch report: for each span with passages in a period, its assessment
 * (stored in the archive, as assess does) and the figures of its condition report —
 * PNG and vector PDF charts, the rendered 3-D girder — in
 * OUT/<bridge>/span-<n>/<period>/, and the paged condition report laid out from a
 * template (report.pdf, page-N.png) with those charts as vector drawings — written
 * into a temporary folder that replaces the final one only when complete
 * (sw_pipeline_report); the paths written on stdout. */
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "sw_pipeline.h"
#include "sw_render.h"

int cli_cmd_report(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {
      {"config", required_argument, NULL, 'c'},   {"archive", required_argument, NULL, 'a'},
      {"period", required_argument, NULL, 'p'},   {"baseline", required_argument, NULL, 'b'},
      {"output", required_argument, NULL, 'o'},   {"span", required_argument, NULL, 's'},
      {"dpi", required_argument, NULL, 'd'},      {"render-threads", required_argument, NULL, 't'},
      {"template", required_argument, NULL, 'T'}, {"lang", required_argument, NULL, 'L'},
      {"page-dpi", required_argument, NULL, 'P'}, {"no-index", no_argument, NULL, 'N'},
      {"help", no_argument, NULL, 'h'},           {NULL, 0, NULL, 0}};
  const char *cfg_path = NULL, *archive = NULL, *period = NULL, *baseline = NULL, *out = NULL;
  const char *tmpl_path = NULL, *lang = NULL;
  long only_span = 0, dpi = 150, threads = 1, page_dpi = 100;
  bool with_index = true;
  char *end;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":c:a:o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'c': cfg_path = optarg; break;
    case 'a': archive = optarg; break;
    case 'p': period = optarg; break;
    case 'b': baseline = optarg; break;
    case 'o': out = optarg; break;
    case 's':
      only_span = strtol(optarg, &end, 10);
      if (*end || only_span < 1)
        return cli_usage_error(g, "report", "--span %s: expected a span number", optarg);
      break;
    case 'd':
      dpi = strtol(optarg, &end, 10);
      if (*end || dpi < 50 || dpi > 600)
        return cli_usage_error(g, "report", "--dpi %s: expected 50 to 600", optarg);
      break;
    case 't':
      threads = strtol(optarg, &end, 10);
      if (*end || threads < 0 || threads > 32)
        return cli_usage_error(g, "report", "--render-threads %s: expected 0 to 32", optarg);
      break;
    case 'T': tmpl_path = optarg; break;
    case 'N': with_index = false; break;
    case 'L':
      lang = optarg; /* a language with a catalogue (po/<lang>.po): checked when it is opened */
      break;
    case 'P':
      page_dpi = strtol(optarg, &end, 10);
      if (*end || page_dpi < 30 || page_dpi > 600)
        return cli_usage_error(g, "report", "--page-dpi %s: expected 30 to 600", optarg);
      break;
    case 'h':
      printf(sw_msg(
          "usage: strainwatch report [-c CONFIG] -a ARCHIVE --period ID -o DIR [--baseline ID] [--span N]\n"
          "                          [--dpi D] [--render-threads N] [--template FILE | --lang LANG]\n"
          "                          [--page-dpi D] [--no-index]\n"
          "       (-c, -a, -o are also --config, --archive, --output)\n"
          "Assesses every span with passages in period ID (as 'assess', stored in the archive)\n"
          "and writes its figures to DIR/<bridge>/span-<n>/<ID>/: assessment.json, the strain\n"
          "history and free-vibration spectrum of the period's median passage (its record file\n"
          "read again), deflection from strain, peak-strain envelope, degradation map, strain\n"
          "mode shapes, the calibration curve of each finding, the trends over the periods, f1\n"
          "against temperature, the fatigue S-N diagram and damage of the span's fatigue\n"
          "details (fig-11-fatigue), the period's train-mass histogram per train type\n"
          "(fig-12-loads), the gauges' health (fig-14-health), as PNG (1600x1000 at --dpi,\n"
          "default 150) and vector PDF, and the\n"
          "3-D girder\n"
          "(fig-9-girder.png, OSMesa, --render-threads llvmpipe threads, default 1), and the\n"
          "paged condition report laid out from a template with those figures: report.pdf\n"
          "(A4, vector charts) and page-1.png ... (--page-dpi, default 100). The template\n"
          "is the built-in one of --lang (default en; zh-CN: Chinese; any language with a\n"
          "catalogue po/LANG.po: the figures', tables' and reasons' words in it) or\n"
          "--template FILE (format: templates/README.md). The folder appears complete or not\n"
          "at all.\n"
          "Then the bridge's overview DIR/<bridge>/index.json and index.pdf, the latest\n"
          "condition of every span in the archive; --no-index leaves it out (a line run with\n"
          "an archive per span builds the overviews with 'strainwatch index').\n"));
      return 0;
    default: return cli_option_error(g, "report", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "report", argv[optind]);
  if (!archive) return cli_usage_error(g, "report", "-a ARCHIVE is required");
  if (!period) return cli_usage_error(g, "report", "--period ID is required");
  if (!out) return cli_usage_error(g, "report", "-o DIR is required");
  if (tmpl_path && lang)
    return cli_usage_error(g, "report", "--template and --lang: give one (--lang picks a built-in template)");
  int rc = cli_check_request(g, "report", period, baseline, archive);
  if (rc) return rc;
  /* library-global state: the Mesa driver and its threads, before any renderer */
  if (sw_render_setup_env(&g->ctx, (int)threads) != SW_OK) return cli_fail(g, g->ctx.status);
  sw_report_options_t o;
  sw_report_options_init(&o);
  o.config_path = cfg_path, o.archive = archive, o.period = period, o.baseline = baseline, o.out_dir = out;
  o.span = only_span > UINT_MAX ? UINT_MAX : (unsigned)only_span, o.dpi = (int)dpi,
  o.page_dpi = (int)page_dpi;
  o.template_path = tmpl_path, o.lang = lang, o.index = with_index, o.out = stdout;
  sw_status_t st = sw_pipeline_report(&g->ctx, &o, NULL);
  return st == SW_OK ? 0 : cli_fail(g, st);
}
