/* The overviews of a railway line whose spans have an archive each (a line run,
 * one Slurm array task per share of the spans): every bridge's OUT/<bridge>/index.json
 * and index.pdf, and the line's OUT/index.json and index.pdf, from the latest
 * assessment stored in each span's archive. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "sw_pipeline.h"
#include "sw_report.h"

sw_status_t sw_pipeline_unit_archive(sw_ctx_t *ctx, char *buf, size_t n, const char *adir, const char *bridge,
                                     unsigned span) {
  if (snprintf(buf, n, "%s/%s/span-%u.sqlite", adir, bridge, span) >= (int)n)
    return sw_fail(ctx, SW_ECANTCREAT, "%.80s...: archive path too long", adir);
  return SW_OK;
}

sw_status_t sw_pipeline_line_index(sw_ctx_t *ctx, const sw_line_t *line, const char *adir,
                                   const char *out_dir, const char *lang, FILE *out) {
  char gen[64], path[4200], dir[4200];
  sw_status_t st = sw_pipeline_generated_time(ctx, gen, sizeof gen);
  /* the overviews' and the site's language */
  sw_tr_t *tr = NULL;
  if (st == SW_OK) st = sw_tr_open(ctx, NULL, lang ? lang : "en", &tr);
  sw_index_rows_t all = {0};
  for (unsigned b = 0; st == SW_OK && b < line->file->bridges_count; b++) {
    const char *name = line->cfg[b]->bridge.name;
    sw_index_rows_t rows = {0};
    for (size_t u = 0; st == SW_OK && u < line->n_units; u++) {
      const sw_line_unit_t *un = &line->units[u];
      if (un->bridge != b) continue;
      st = sw_pipeline_unit_archive(ctx, path, sizeof path, adir, name, un->span);
      if (st) break;
      size_t before = rows.n;
      if (access(path, F_OK) == 0) {
        sw_archive_t *a = NULL;
        st = sw_archive_open(ctx, path, &a);
        if (st == SW_OK) st = sw_index_rows_add_archive(ctx, &rows, a, name);
        sw_archive_close(a);
      }
      /* a span whose archive has no assessment (yet) is listed as such */
      if (st == SW_OK && rows.n == before) st = sw_index_rows_add_empty(ctx, &rows, name, un->span);
    }
    if (st == SW_OK && snprintf(dir, sizeof dir, "%s/%s", out_dir, name) >= (int)sizeof dir)
      st = sw_fail(ctx, SW_ECANTCREAT, "%.80s...: output path too long", out_dir);
    if (st == SW_OK) st = sw_mkdir_p(ctx, dir);
    if (st == SW_OK) st = sw_report_index_write(ctx, &rows, NULL, name, dir, gen, tr);
    if (st == SW_OK && out) fprintf(out, "%s/index.json\n%s/index.pdf\n", dir, dir);
    if (st == SW_OK) st = sw_index_rows_take(ctx, &all, &rows);
    sw_index_rows_free(&rows);
  }
  if (st == SW_OK) st = sw_mkdir_p(ctx, out_dir);
  if (st == SW_OK) st = sw_report_index_write(ctx, &all, line->file->name, NULL, out_dir, gen, tr);
  if (st == SW_OK && out) fprintf(out, "%s/index.json\n%s/index.pdf\n", out_dir, out_dir);
  /* the static site of the line's output folder */
  sw_template_t *t = NULL;
  if (st == SW_OK) st = sw_template_builtin(ctx, lang ? lang : "en", &t);
  if (st == SW_OK) st = sw_template_translate(ctx, t, tr);
  if (st == SW_OK) st = sw_report_site_write(ctx, out_dir, line->file->name, t, &all, out, NULL);
  sw_template_destroy(t);
  sw_tr_close(tr);
  sw_index_rows_free(&all);
  return st;
}

void sw_index_options_init(sw_index_options_t *o) { memset(o, 0, sizeof *o); }

sw_status_t sw_pipeline_index(sw_ctx_t *ctx, const sw_index_options_t *o) {
  if (access(o->archive_dir, R_OK | X_OK) != 0)
    return sw_fail(ctx, SW_ENOINPUT, "%s: no such archive folder", o->archive_dir);
  sw_line_t *line = NULL;
  sw_status_t st = sw_line_load_file(ctx, o->line_path, &line);
  if (st == SW_OK) st = sw_pipeline_line_index(ctx, line, o->archive_dir, o->out_dir, o->lang, o->out);
  sw_line_destroy(line);
  return st;
}
