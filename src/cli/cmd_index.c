/* strainwatch index: the overviews of a railway line whose spans have an archive
 * each (a line run, one Slurm array task per share of the spans): every bridge's
 * OUT/<bridge>/index.json and index.pdf, and the line's OUT/index.json and index.pdf,
 * from the latest assessment stored in each span's archive. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sw_report.h"

sw_status_t cli_unit_archive(sw_ctx_t *ctx, char *buf, size_t n, const char *adir, const char *bridge, unsigned span) {
  if (snprintf(buf, n, "%s/%s/span-%u.sqlite", adir, bridge, span) >= (int)n)
    return sw_fail(ctx, SW_ECANTCREAT, "%.80s...: archive path too long", adir);
  return SW_OK;
}

sw_status_t cli_line_index(cli_globals_t *g, const sw_line_t *line, const char *adir, const char *out) {
  char gen[64], path[4200], dir[4200];
  sw_status_t st = cli_generated_time(&g->ctx, gen, sizeof gen);
  sw_index_rows_t all = {0};
  for (unsigned b = 0; st == SW_OK && b < line->file->bridges_count; b++) {
    const char *name = line->cfg[b]->bridge.name;
    sw_index_rows_t rows = {0};
    for (size_t u = 0; st == SW_OK && u < line->n_units; u++) {
      const sw_line_unit_t *un = &line->units[u];
      if (un->bridge != b) continue;
      st = cli_unit_archive(&g->ctx, path, sizeof path, adir, name, un->span);
      if (st) break;
      size_t before = rows.n;
      if (access(path, F_OK) == 0) {
        sw_archive_t *a = NULL;
        st = sw_archive_open(&g->ctx, path, &a);
        if (st == SW_OK) st = sw_index_rows_add_archive(&g->ctx, &rows, a, name);
        sw_archive_close(a);
      }
      /* a span whose archive has no assessment (yet) is listed as such */
      if (st == SW_OK && rows.n == before) st = sw_index_rows_add_empty(&g->ctx, &rows, name, un->span);
    }
    if (st == SW_OK && snprintf(dir, sizeof dir, "%s/%s", out, name) >= (int)sizeof dir)
      st = sw_fail(&g->ctx, SW_ECANTCREAT, "%.80s...: output path too long", out);
    if (st == SW_OK) st = sw_mkdir_p(&g->ctx, dir);
    if (st == SW_OK) st = sw_report_index_write(&g->ctx, &rows, NULL, name, dir, gen);
    if (st == SW_OK) printf("%s/index.json\n%s/index.pdf\n", dir, dir);
    if (st == SW_OK) st = sw_index_rows_take(&g->ctx, &all, &rows);
    sw_index_rows_free(&rows);
  }
  if (st == SW_OK) st = sw_mkdir_p(&g->ctx, out);
  if (st == SW_OK) st = sw_report_index_write(&g->ctx, &all, line->file->name, NULL, out, gen);
  if (st == SW_OK) printf("%s/index.json\n%s/index.pdf\n", out, out);
  sw_index_rows_free(&all);
  return st;
}

int cli_cmd_index(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {{"line", required_argument, NULL, 'l'},
                                       {"archive", required_argument, NULL, 'a'},
                                       {"output", required_argument, NULL, 'o'},
                                       {"help", no_argument, NULL, 'h'},
                                       {NULL, 0, NULL, 0}};
  const char *line_path = NULL, *adir = NULL, *out = NULL;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":l:a:o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'l': line_path = optarg; break;
    case 'a': adir = optarg; break;
    case 'o': out = optarg; break;
    case 'h':
      printf("usage: strainwatch index -l LINE -a ARCHIVE_DIR -o DIR\n"
             "       (-l, -a, -o are also --line, --archive, --output)\n"
             "Builds the overviews of the line: DIR/<bridge>/index.json and index.pdf for every\n"
             "bridge and DIR/index.json and index.pdf for the whole line, the latest assessment\n"
             "of every span from its archive ARCHIVE_DIR/<bridge>/span-<n>.sqlite (a span with\n"
             "none yet is listed as not assessed). The final step of a line run split into\n"
             "shards ('run --line ... --shard I/N', a Slurm array): submit it with\n"
             "--dependency=afterok on the array. Prints the paths written.\n");
      return 0;
    case ':': return cli_usage_error(g, "index", "option '%s' needs a value", argv[optind - 1]);
    default: return cli_usage_error(g, "index", "unknown option '%s'", argv[optind - 1]);
    }
  }
  if (optind < argc) return cli_usage_error(g, "index", "unexpected argument '%s'", argv[optind]);
  if (!line_path) return cli_usage_error(g, "index", "-l LINE is required (the line file)");
  if (!adir) return cli_usage_error(g, "index", "-a ARCHIVE_DIR is required (the folder of the span archives)");
  if (!out) return cli_usage_error(g, "index", "-o DIR is required");
  if (access(adir, R_OK | X_OK) != 0)
    return cli_fail(g, sw_fail(&g->ctx, SW_ENOINPUT, "%s: no such archive folder", adir));
  sw_line_t *line = NULL;
  sw_status_t st = sw_line_load_file(&g->ctx, line_path, &line);
  if (st == SW_OK) st = cli_line_index(g, line, adir, out);
  sw_line_destroy(line);
  if (st == SW_OK && fflush(stdout) != 0) st = sw_fail(&g->ctx, SW_EIO, "cannot write to stdout");
  return st == SW_OK ? 0 : cli_fail(g, st);
}
