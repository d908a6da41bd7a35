/* strainwatch index: the overviews of a railway line whose spans have an archive
 * each (a line run, one Slurm array task per share of the spans): every bridge's
 * OUT/<bridge>/index.json and index.pdf, and the line's OUT/index.json and index.pdf,
 * from the latest assessment stored in each span's archive. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "sw_pipeline.h"

int cli_cmd_index(cli_globals_t *g, int argc, char **argv) {
  static const struct option opts[] = {
      {"line", required_argument, NULL, 'l'},   {"archive", required_argument, NULL, 'a'},
      {"output", required_argument, NULL, 'o'}, {"lang", required_argument, NULL, 'L'},
      {"help", no_argument, NULL, 'h'},         {NULL, 0, NULL, 0}};
  const char *line_path = NULL, *adir = NULL, *out = NULL, *lang = NULL;
  int c;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":l:a:o:h", opts, NULL)) != -1) {
    switch (c) {
    case 'l': line_path = optarg; break;
    case 'a': adir = optarg; break;
    case 'o': out = optarg; break;
    case 'L': lang = optarg; break;
    case 'h':
      printf(sw_msg("usage: strainwatch index -l LINE -a ARCHIVE_DIR -o DIR [--lang LANG]\n"
                    "       (-l, -a, -o are also --line, --archive, --output)\n"
                    "Builds the overviews of the line: DIR/<bridge>/index.json and index.pdf for every\n"
                    "bridge and DIR/index.json and index.pdf for the whole line, the latest assessment\n"
                    "of every span from its archive ARCHIVE_DIR/<bridge>/span-<n>.sqlite (a span with\n"
                    "none yet is listed as not assessed). The final step of a line run split into\n"
                    "shards ('run --line ... --shard I/N', a Slurm array): submit it with\n"
                    "--dependency=afterok on the array. Prints the paths written.\n"));
      return 0;
    default: return cli_option_error(g, "index", c, argv);
    }
  }
  if (optind < argc) return cli_extra_argument(g, "index", argv[optind]);
  if (!line_path) return cli_usage_error(g, "index", "-l LINE is required (the line file)");
  if (!adir)
    return cli_usage_error(g, "index", "-a ARCHIVE_DIR is required (the folder of the span archives)");
  if (!out) return cli_usage_error(g, "index", "-o DIR is required");
  sw_index_options_t o;
  sw_index_options_init(&o);
  o.line_path = line_path, o.archive_dir = adir, o.out_dir = out, o.out = stdout, o.lang = lang;
  sw_status_t st = sw_pipeline_index(&g->ctx, &o);
  if (st == SW_OK && fflush(stdout) != 0) st = sw_fail(&g->ctx, SW_EIO, "cannot write to stdout");
  return st == SW_OK ? 0 : cli_fail(g, st);
}
