/* Benchmark of the render module: a full figure of the preset bridge (all spans,
 * static deflection and strain, a degradation zone, sensors) at 1600 × 1000 px with
 * PNG encoding, one renderer reused across figures, at LP_NUM_THREADS 1 and 2 (each in
 * a child process, since Mesa reads the thread count once per process). Prints the
 * median of several runs; no assertions. Usage: bench_render [DIR] — with DIR, the
 * figures are written there (render-t1.png, render-t2.png), else to a temporary name. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "sw_config.h"
#include "sw_core.h"
#include "sw_model.h"
#include "sw_render.h"

#define RUNS 9
#define W_PX 1600
#define H_PX 1000

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Bottom-fibre strain (µε) at node j from the curvature of the Hermite elements:
 * ε = -w''·y_b with w down (sagging: w'' < 0, soffit in tension). */
static double node_strain_ue(const sw_span_model_t *s, const double *u, size_t j) {
  double ddN[4];
  size_t e = sw_span_shape(s, s->x_node[j], NULL, NULL, ddN);
  double k = 0;
  for (int q = 0; q < 4; q++) {
    int d = s->dof[2 * e + (size_t)q];
    if (d >= 0) k += ddN[q] * u[d];
  }
  return -k * s->z_na_elem[e] * 1e6;
}

static int run(int threads, const char *dir) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_config_t *cfg = NULL;
  sw_bridge_model_t *m = NULL;
  sw_renderer_t *r = NULL;
  double *u[8] = {0}, *e[8] = {0};
  int rc = 1;
  if (sw_render_setup_env(&ctx, threads) || sw_config_load_preset(&ctx, "yang-zhuang", &cfg)) goto out;
  sw_cfg_damage_t zone = {.span = 2, .x_m = 16.0, .length_m = 1.0, .alpha = 0.30};
  if (sw_bridge_model_create(&ctx, cfg, &zone, 1, &m) || m->n_spans > 8) goto out;
  sw_render_span_t spans[8];
  for (size_t i = 0; i < m->n_spans; i++) {
    const sw_span_model_t *s = &m->spans[i];
    u[i] = calloc(s->n_dof, sizeof *u[i]);
    e[i] = calloc(s->n_nodes, sizeof *e[i]);
    if (!u[i] || !e[i]) goto out;
    sw_span_add_point_load(s, s->span_m / 2, 1.0e6, u[i]);
    sw_span_static(s, u[i], u[i]);
    for (size_t j = 0; j < s->n_nodes; j++)
      e[i][j] = node_strain_ue(s, u[i], j);
    spans[i] = (sw_render_span_t){.u = u[i], .strain_ue = e[i]};
  }
  sw_render_scene_t sc = {.model = m,
                          .spans = spans,
                          .damage = &zone,
                          .n_damage = 1,
                          .span = "all",
                          .period = "bench",
                          .note = "1 MN at each midspan"};
  double t0 = sw_clock_s();
  if (sw_renderer_create(&ctx, W_PX, H_PX, NULL, &r)) goto out;
  double t_create = sw_clock_s() - t0;
  char path[4096];
  if (dir)
    snprintf(path, sizeof path, "%s/render-t%d.png", dir, threads);
  else
    snprintf(path, sizeof path, "/tmp/bench_render_%ld_t%d.png", (long)getpid(), threads);
  double draw[RUNS], png[RUNS], total[RUNS];
  for (int k = -1; k < RUNS; k++) { /* k = -1: warm-up (shader compilation, font loading) */
    double a = sw_clock_s();
    if (sw_renderer_draw(&ctx, r, &sc)) goto out;
    double b = sw_clock_s();
    if (sw_render_write_png(&ctx, r, path)) goto out;
    double c = sw_clock_s();
    if (k >= 0) draw[k] = b - a, png[k] = c - b, total[k] = c - a;
  }
  if (!dir) remove(path);
  qsort(draw, RUNS, sizeof *draw, cmp_double);
  qsort(png, RUNS, sizeof *png, cmp_double);
  qsort(total, RUNS, sizeof *total, cmp_double);
  printf("LP_NUM_THREADS=%d  %s  %dx%d supersample 3: create %.0f ms; median of %d: draw %.0f ms, "
         "PNG %.0f ms, figure %.0f ms (min %.0f, max %.0f)\n",
         threads, sw_renderer_info(r)->gl_renderer, W_PX, H_PX, 1e3 * t_create, RUNS, 1e3 * draw[RUNS / 2],
         1e3 * png[RUNS / 2], 1e3 * total[RUNS / 2], 1e3 * total[0], 1e3 * total[RUNS - 1]);
  rc = 0;
out:
  if (rc) fprintf(stderr, "bench_render: %s\n", ctx.msg);
  sw_renderer_destroy(r);
  for (size_t i = 0; i < 8; i++)
    free(u[i]), free(e[i]);
  sw_bridge_model_destroy(m);
  sw_config_destroy(cfg);
  return rc;
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : NULL;
  int rc = 0;
  const int threads[2] = {1, 2};
  for (int k = 0; k < 2; k++) {
    fflush(stdout);
    pid_t pid = fork();
    if (pid < 0) return 1;
    if (pid == 0) {
      int c = run(threads[k], dir);
      fflush(stdout);
      _exit(c);
    }
    int status = 0;
    if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) rc = 1;
  }
  return rc;
}
