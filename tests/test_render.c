/* Tests of the render module: a golden image of the preset bridge with a degradation
 * zone under static point loads (strain from statics, deflection from the FE model),
 * properties that a wrong picture fails (colours, girder where the camera puts it,
 * colour-bar ends and colours, deflection moving the soffit by the magnified amount in
 * pixels, the zone outline where it is projected, renderer reuse), determinism at 1
 * and 2 llvmpipe threads, the PNG writer and the error paths.
 *
 * Golden image: tests/reference/render/golden-span2.png; SW_UPDATE_REFERENCE=1
 * rewrites it. On a mismatch the new image and a diff are kept in render-out/ of the
 * working directory (the build's tests folder under ctest) and their paths printed. */
#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "sw_config.h"
#include "sw_core.h"
#include "sw_model.h"
#include "sw_plot.h"
#include "sw_render.h"
#include "sw_report.h"

#define GW 640 /* golden image size: small enough for the repository */
#define GH 400

/* Golden tolerance. On the machine that made the reference the image is identical
 * byte for byte (llvmpipe is deterministic, text unhinted); the tolerance is for
 * another Mesa/LLVM, pixman or FreeType build: channel differences up to 2 levels
 * anywhere (rounding of lighting and of the box filter, glyph coverage), and at most
 * GOLD_MAX_BAD pixels differing more (edge pixels that a different rasterisation rule
 * flips). 50 px is below the ink of the smallest element, a 10 px span label
 * (~150 px), so a missing or moved label, zone or girder fails. */
#define GOLD_CHANNEL_TOL 2
#define GOLD_MAX_BAD 50

typedef struct fixture {
  sw_config_t *cfg;
  sw_bridge_model_t *m;
  sw_cfg_damage_t zone;
  double *u[3], *e[3];
  sw_render_span_t spans[3];
  sw_render_scene_t sc;
} fixture_t;

/* Bottom-fibre strain of a simply supported span under P at a (local x), from statics
 * (M = P b x / L left of the load, P a (L - x) / L right of it, none on the overhangs)
 * and the element's damaged section: ε = M y_b / EI, in µε. */
static double statics_strain_ue(const sw_span_model_t *s, double P, double a, size_t j) {
  double x = s->x_node[j], L = s->span_m, M = 0;
  if (x > 0 && x < L) M = x <= a ? P * (L - a) * x / L : P * a * (L - x) / L;
  size_t e = j < s->n_elem ? j : s->n_elem - 1;
  return M * s->z_na_elem[e] / s->EI_elem[e] * 1e6;
}

/* The preset (three 32.6 m box girders), a 2 m zone of 30 % on span 2 centred 16 m
 * from the fixed bearing, 1 MN at 0.4 L on spans 1 and 3 and 2 MN at mid-span 2. */
static int fixture_make(fixture_t *f) {
  memset(f, 0, sizeof *f);
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  if (sw_config_load_preset(&ctx, "yang-zhuang", &f->cfg) != SW_OK) goto fail;
  f->zone = (sw_cfg_damage_t){.span = 2, .x_m = 16.0, .length_m = 2.0, .alpha = 0.30};
  if (sw_bridge_model_create(&ctx, f->cfg, &f->zone, 1, &f->m) != SW_OK || f->m->n_spans != 3) goto fail;
  for (size_t i = 0; i < 3; i++) {
    const sw_span_model_t *s = &f->m->spans[i];
    double P = i == 1 ? 2.0e6 : 1.0e6, a = i == 1 ? s->span_m / 2 : 0.4 * s->span_m;
    f->u[i] = calloc(s->n_dof, sizeof *f->u[i]);
    f->e[i] = calloc(s->n_nodes, sizeof *f->e[i]);
    if (!f->u[i] || !f->e[i]) goto fail;
    sw_span_add_point_load(s, a, P, f->u[i]);
    sw_span_static(s, f->u[i], f->u[i]);
    for (size_t j = 0; j < s->n_nodes; j++)
      f->e[i][j] = statics_strain_ue(s, P, a, j);
    f->spans[i] = (sw_render_span_t){.u = f->u[i], .strain_ue = f->e[i]};
  }
  f->sc = (sw_render_scene_t){.model = f->m,
                              .spans = f->spans,
                              .damage = &f->zone,
                              .n_damage = 1,
                              .focus_span = 2,
                              .span = "2",
                              .period = "2026-11",
                              .note = "static 2 MN at mid-span"};
  return 0;
fail:
  fprintf(stderr, "fixture: %s\n", ctx.msg);
  return -1;
}

static void fixture_free(fixture_t *f) {
  for (size_t i = 0; i < 3; i++)
    free(f->u[i]), free(f->e[i]);
  sw_bridge_model_destroy(f->m);
  sw_config_destroy(f->cfg);
}

static sw_renderer_t *renderer(size_t w, size_t h) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_renderer_t *r = NULL;
  if (sw_renderer_create(&ctx, w, h, NULL, &r) != SW_OK) fprintf(stderr, "renderer: %s\n", ctx.msg);
  CHECK(r != NULL);
  return r;
}

static int draw(sw_renderer_t *r, const sw_render_scene_t *sc) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_status_t st = sw_renderer_draw(&ctx, r, sc);
  if (st) fprintf(stderr, "draw: %s\n", ctx.msg);
  CHECK(st == SW_OK);
  return st == SW_OK ? 0 : -1;
}

static unsigned char *rgba_of(const sw_renderer_t *r) {
  size_t w, h;
  sw_renderer_pixels(r, &w, &h, NULL);
  unsigned char *p = malloc(w * h * 4);
  if (p) sw_renderer_copy_rgba(r, p);
  return p;
}

static const unsigned char *px_at(const unsigned char *rgba, size_t w, long x, long y) {
  return rgba + ((size_t)y * w + (size_t)x) * 4;
}

static bool is_background(const unsigned char *p) { return p[0] >= 250 && p[1] >= 250 && p[2] >= 250; }

static double rgb_dist(const unsigned char *p, const double rgb[3]) {
  double d = 0;
  for (int i = 0; i < 3; i++)
    d += pow(p[i] - 255.0 * rgb[i], 2);
  return sqrt(d);
}

static const char *out_dir(void) {
  static char dir[4096]; /* test-local: the folder of kept images */
  if (!dir[0]) {
    if (!getcwd(dir, sizeof dir - 16)) snprintf(dir, sizeof dir, ".");
    strcat(dir, "/render-out");
    mkdir(dir, 0777);
  }
  return dir;
}

/* ---- determinism across processes and thread counts ---- */

static int child_render(int threads, const char *path) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  fixture_t f;
  if (sw_render_setup_env(&ctx, threads) != SW_OK || fixture_make(&f) != 0) return 1;
  sw_renderer_t *r = NULL;
  int rc = 1;
  if (sw_renderer_create(&ctx, 1600, 1000, NULL, &r) == SW_OK && sw_renderer_draw(&ctx, r, &f.sc) == SW_OK &&
      sw_render_write_png(&ctx, r, path) == SW_OK)
    rc = 0;
  if (rc) fprintf(stderr, "child %d: %s\n", threads, ctx.msg);
  sw_renderer_destroy(r);
  fixture_free(&f);
  return rc;
}

static unsigned char *slurp(const char *path, size_t *n) {
  FILE *fp = fopen(path, "rb");
  if (!fp) return NULL;
  fseek(fp, 0, SEEK_END);
  long len = ftell(fp);
  fseek(fp, 0, SEEK_SET);
  unsigned char *b = len > 0 ? malloc((size_t)len) : NULL;
  if (b && fread(b, 1, (size_t)len, fp) != (size_t)len) free(b), b = NULL;
  fclose(fp);
  *n = b ? (size_t)len : 0;
  return b;
}

/* Mesa reads LP_NUM_THREADS once per process, so each count renders in a child
 * forked before this process touches OSMesa. Two children at 1 thread, one at 2. */
static void test_determinism(void) {
  const int threads[3] = {1, 1, 2};
  char path[3][4200];
  for (int k = 0; k < 3; k++) {
    snprintf(path[k], sizeof path[k], "%s/determinism-%d-t%d.png", out_dir(), k, threads[k]);
    fflush(stdout), fflush(stderr);
    pid_t pid = fork();
    CHECK(pid >= 0);
    if (pid == 0) _exit(child_render(threads[k], path[k]));
    int status = 0;
    CHECK(waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  size_t n[3];
  unsigned char *b[3];
  for (int k = 0; k < 3; k++)
    b[k] = slurp(path[k], &n[k]);
  CHECK(b[0] && b[1] && b[2]);
  if (b[0] && b[1] && b[2]) {
    CHECK(n[0] == n[1] && memcmp(b[0], b[1], n[0]) == 0); /* same input, same bytes */
    CHECK(n[0] == n[2] && memcmp(b[0], b[2], n[0]) == 0); /* and at 2 threads too */
    printf("determinism: 1600x1000 PNG of %zu bytes; repeated run %s, 1 vs 2 threads %s\n", n[0],
           n[0] == n[1] && !memcmp(b[0], b[1], n[0]) ? "identical" : "DIFFERENT",
           n[0] == n[2] && !memcmp(b[0], b[2], n[0]) ? "identical" : "DIFFERENT");
  }
  for (int k = 0; k < 3; k++)
    free(b[k]), remove(path[k]);
}

/* ---- errors ---- */

static void test_errors(const fixture_t *f) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  sw_renderer_t *r = NULL;
  CHECK(sw_render_setup_env(&ctx, -1) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "-1");
  CHECK(sw_render_setup_env(&ctx, SW_RENDER_THREADS_MAX + 1) == SW_EUSAGE);

  CHECK(sw_renderer_create(&ctx, 0, 400, NULL, &r) == SW_EUSAGE && r == NULL);
  CHECK_CONTAINS(ctx.msg, "0 × 400");
  CHECK(sw_renderer_create(&ctx, 640, 0, NULL, &r) == SW_EUSAGE && r == NULL);
  CHECK(sw_renderer_create(&ctx, 6000, 400, NULL, &r) == SW_EUSAGE && r == NULL); /* 18000 px at 3x */
  CHECK_CONTAINS(ctx.msg, "16384");
  sw_render_opts_t o;
  sw_render_opts_default(&o);
  o.supersample = 0;
  CHECK(sw_renderer_create(&ctx, 64, 64, &o, &r) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "supersample");
  sw_render_opts_default(&o);
  o.elevation_deg = NAN;
  CHECK(sw_renderer_create(&ctx, 64, 64, &o, &r) == SW_EUSAGE);

  /* a driver Mesa does not have would crash it: the renderer refuses first */
  CHECK(setenv("GALLIUM_DRIVER", "no-such-driver", 1) == 0);
  CHECK(sw_renderer_create(&ctx, 64, 64, NULL, &r) == SW_EUNAVAILABLE && r == NULL);
  CHECK_CONTAINS(ctx.msg, "GALLIUM_DRIVER=no-such-driver");
  CHECK(sw_render_setup_env(&ctx, 2) == SW_OK);

  r = renderer(GW, GH);
  if (!r) return;
  double px, py;
  CHECK(sw_renderer_project(r, &f->m->spans[1], 0, 0, 0, &px, &py) == SW_EUSAGE); /* nothing drawn */
  CHECK(sw_render_write_png(&ctx, r, "never.png") == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "never.png");

  sw_render_scene_t sc = f->sc;
  sc.model = NULL;
  CHECK(sw_renderer_draw(&ctx, r, &sc) == SW_EUSAGE);
  sc = f->sc;
  sc.strain_range_given = true, sc.strain_min_ue = 5, sc.strain_max_ue = 5;
  CHECK(sw_renderer_draw(&ctx, r, &sc) == SW_EUSAGE);
  CHECK_CONTAINS(ctx.msg, "min < max");
  sc = f->sc;
  sc.focus_span = 4;
  CHECK(sw_renderer_draw(&ctx, r, &sc) == SW_EUSAGE);
  sc = f->sc;
  sc.magnification = -1;
  CHECK(sw_renderer_draw(&ctx, r, &sc) == SW_EUSAGE);
  /* a NaN strain names span and node */
  size_t n2 = f->m->spans[1].n_nodes;
  double *bad = malloc(n2 * sizeof *bad);
  if (bad) {
    memcpy(bad, f->e[1], n2 * sizeof *bad);
    bad[7] = NAN;
    sw_render_span_t spans[3] = {f->spans[0], f->spans[1], f->spans[2]};
    spans[1].strain_ue = bad;
    sc = f->sc;
    sc.spans = spans;
    CHECK(sw_renderer_draw(&ctx, r, &sc) == SW_EDATA);
    CHECK_CONTAINS(ctx.msg, "span 2, node 7");
    free(bad);
  }
  CHECK(!sw_renderer_info(r)->drawn);

  /* an unwritable path is named */
  CHECK(draw(r, &f->sc) == 0);
  const char *nowhere = "/nonexistent-folder-of-strainwatch/figure.png";
  CHECK(sw_render_write_png(&ctx, r, nowhere) == SW_ECANTCREAT);
  CHECK_CONTAINS(ctx.msg, nowhere);
  sw_renderer_destroy(r);
  sw_renderer_destroy(NULL);
}

/* ---- golden image ---- */

static int read_png(const char *path, unsigned char **rgba, size_t *w, size_t *h) {
  png_image im;
  memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path)) return -1;
  im.format = PNG_FORMAT_RGBA;
  *w = im.width, *h = im.height;
  *rgba = malloc(PNG_IMAGE_SIZE(im));
  if (!*rgba || !png_image_finish_read(&im, NULL, *rgba, 0, NULL)) {
    png_image_free(&im);
    free(*rgba);
    *rgba = NULL;
    return -1;
  }
  return 0;
}

static void write_png_plain(const char *path, const unsigned char *rgba, size_t w, size_t h) {
  png_image im;
  memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  im.width = (png_uint_32)w, im.height = (png_uint_32)h, im.format = PNG_FORMAT_RGBA;
  if (!png_image_write_to_file(&im, path, 0, rgba, 0, NULL)) fprintf(stderr, "cannot write %s\n", path);
}

static void test_golden(const fixture_t *f, sw_renderer_t *r) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  char ref[4200], got[4200], diff[4200];
  const char *src = __FILE__, *slash = strrchr(src, '/');
  snprintf(ref, sizeof ref, "%.*s/reference/render/golden-span2.png", slash ? (int)(slash - src) : 1,
           slash ? src : ".");
  snprintf(got, sizeof got, "%s/golden-span2.new.png", out_dir());
  snprintf(diff, sizeof diff, "%s/golden-span2.diff.png", out_dir());
  if (draw(r, &f->sc)) return;
  const char *upd = getenv("SW_UPDATE_REFERENCE");
  if (upd && strcmp(upd, "1") == 0) {
    CHECK(sw_render_write_png(&ctx, r, ref) == SW_OK);
    printf("golden: reference rewritten: %s\n", ref);
  }
  unsigned char *want = NULL, *have = rgba_of(r);
  size_t ww = 0, wh = 0;
  if (read_png(ref, &want, &ww, &wh) != 0) {
    CHECK(!"reference image missing or unreadable");
    fprintf(stderr, "golden: cannot read %s (create it with SW_UPDATE_REFERENCE=1)\n", ref);
    CHECK(sw_render_write_png(&ctx, r, got) == SW_OK);
    fprintf(stderr, "golden: new image kept at %s\n", got);
    free(have);
    return;
  }
  CHECK(ww == GW && wh == GH);
  if (ww == GW && wh == GH && have) {
    size_t bad = 0;
    int worst = 0;
    unsigned char *d = malloc((size_t)GW * GH * 4);
    for (size_t k = 0; k < (size_t)GW * GH; k++) {
      int m = 0;
      for (int c = 0; c < 3; c++)
        m = abs(have[4 * k + (size_t)c] - want[4 * k + (size_t)c]) > m
                ? abs(have[4 * k + (size_t)c] - want[4 * k + (size_t)c])
                : m;
      worst = m > worst ? m : worst;
      if (m > GOLD_CHANNEL_TOL) bad++;
      if (d) { /* the reference faded, differences in red */
        unsigned char g =
            (unsigned char)(200 + (want[4 * k] + want[4 * k + 1] + want[4 * k + 2]) / 3 * 55 / 255);
        d[4 * k] = m > GOLD_CHANNEL_TOL ? 255 : g;
        d[4 * k + 1] = m > GOLD_CHANNEL_TOL ? 0 : g;
        d[4 * k + 2] = m > GOLD_CHANNEL_TOL ? 0 : g;
        d[4 * k + 3] = 255;
      }
    }
    printf("golden: %zu pixels beyond %d levels (allowed %d), largest difference %d\n", bad, GOLD_CHANNEL_TOL,
           GOLD_MAX_BAD, worst);
    CHECK(bad <= GOLD_MAX_BAD);
    if (bad > GOLD_MAX_BAD) {
      CHECK(sw_render_write_png(&ctx, r, got) == SW_OK);
      if (d) write_png_plain(diff, d, GW, GH);
      fprintf(stderr, "golden: image differs from %s\n  new image: %s\n  difference: %s\n", ref, got, diff);
    }
    free(d);
  }
  free(want);
  free(have);
}

/* ---- properties ---- */

/* Many distinct colours, the girder where the camera puts it, the colour bar. */
static void test_image_properties(const fixture_t *f, sw_renderer_t *r) {
  if (draw(r, &f->sc)) return;
  const sw_render_info_t *in = sw_renderer_info(r);
  unsigned char *p = rgba_of(r);
  if (!p) return;
  /* distinct colours: a bitmap of the 2^24 RGB values */
  unsigned char *seen = calloc(1u << 21, 1);
  size_t distinct = 0;
  for (size_t k = 0; seen && k < (size_t)GW * GH; k++) {
    uint32_t c = (uint32_t)p[4 * k] << 16 | (uint32_t)p[4 * k + 1] << 8 | p[4 * k + 2];
    if (!(seen[c >> 3] & (1u << (c & 7)))) seen[c >> 3] |= (unsigned char)(1u << (c & 7)), distinct++;
  }
  free(seen);
  printf("image: %zu distinct colours\n", distinct);
  CHECK(distinct >= 2000); /* a blank or flat image has a handful */

  /* the soffit of span 2 at the quarter points: strain colours (saturated), not
   * background or grey */
  const sw_span_model_t *s = &f->m->spans[1];
  for (int q = 1; q <= 3; q++) {
    double x = q * s->span_m / 4, px, py, wq = sw_span_deflection(s, f->u[1], x) * in->magnification;
    CHECK(sw_renderer_project(r, s, x, 0, -wq, &px, &py) == SW_OK);
    CHECK(px > 0 && px < GW && py > 0 && py < GH);
    if (!(px > 2 && px < GW - 2 && py > 2 && py < GH - 2)) continue;
    const unsigned char *c = px_at(p, GW, lround(px - 0.5), lround(py - 0.5));
    int hi = c[0] > c[1] ? (c[0] > c[2] ? c[0] : c[2]) : (c[1] > c[2] ? c[1] : c[2]);
    int lo = c[0] < c[1] ? (c[0] < c[2] ? c[0] : c[2]) : (c[1] < c[2] ? c[1] : c[2]);
    CHECK(!is_background(c));
    CHECK(hi - lo > 40);
  }

  /* colour bar: ends labelled with the data range, drawn in the map's end colours */
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < 3; i++)
    for (size_t j = 0; j < f->m->spans[i].n_nodes; j++)
      lo = fmin(lo, f->e[i][j]), hi = fmax(hi, f->e[i][j]);
  CHECK(in->has_colorbar && in->n_ticks >= 3);
  CHECK_ABS(in->strain_min_ue, lo, 0);
  CHECK_ABS(in->strain_max_ue, hi, 0);
  if (in->n_ticks >= 2) {
    CHECK_ABS(strtod(in->tick_label[0], NULL), lo, 0.005); /* lo is 0: no minus sign */
    CHECK_ABS(strtod(in->tick_label[in->n_ticks - 1], NULL), hi, 0.005);
  }
  double x0 = in->colorbar_px[0], y0 = in->colorbar_px[1], bw = in->colorbar_px[2], bh = in->colorbar_px[3];
  CHECK(bw >= 5 && bh >= 100 && x0 + bw < GW && y0 + bh < GH);
  double v0[3], v1[3];
  sw_colormap(SW_COLORMAP_VIRIDIS, 0, v0);
  sw_colormap(SW_COLORMAP_VIRIDIS, 1, v1);
  long cx = lround(x0 + bw / 2);
  CHECK(rgb_dist(px_at(p, GW, cx, lround(y0 + 1)), v1) < 4);      /* top: viridis(1) */
  CHECK(rgb_dist(px_at(p, GW, cx, lround(y0 + bh - 2)), v0) < 4); /* bottom: viridis(0) */
  free(p);

  /* a given range is printed at its ends, with a typographic minus */
  sw_render_scene_t sc = f->sc;
  sc.strain_range_given = true, sc.strain_min_ue = -12.5, sc.strain_max_ue = 87.25;
  if (draw(r, &sc)) return;
  CHECK(in->n_ticks >= 3);
  CHECK_STR(in->tick_label[0], "\u221212.5");
  CHECK_STR(in->tick_label[in->n_ticks - 1], "87.25");
  for (size_t k = 1; k + 1 < in->n_ticks; k++)
    CHECK(in->tick_ue[k] > -12.5 && in->tick_ue[k] < 87.25);
  CHECK_STR(in->tick_label[1], "0");

  /* magnification: as given, printed; automatic: 1, 2 or 5 × 10^k, peak ≈ depth/20 */
  sc = f->sc;
  sc.magnification = 2000;
  if (draw(r, &sc)) return;
  CHECK_STR(in->magnification_label, "deflection \u00d7 2000");
  CHECK_ABS(in->magnification, 2000, 0);
  if (draw(r, &f->sc)) return;
  double depth = 3.05; /* preset: soffit to the top of the deck */
  double mant = in->magnification / pow(10, floor(log10(in->magnification)));
  CHECK(fabs(mant - 1) < 1e-9 || fabs(mant - 2) < 1e-9 || fabs(mant - 5) < 1e-9);
  double drawn = in->peak_deflection_m * in->magnification;
  CHECK(drawn > depth / 20 / 1.6 && drawn < depth / 20 * 1.6); /* 1-2-5 rounding: within √2.5 */
  CHECK_CONTAINS(in->title, "yang-zhuang");
  CHECK_CONTAINS(in->title, "span 2");
  CHECK_CONTAINS(in->title, "period 2026-11");
}

/* Lowest girder pixel (largest row) of column x below row y_from, the first row of
 * background under the girder. */
static double silhouette_row(const unsigned char *p, long x, long y_from) {
  for (long y = y_from; y < GH; y++)
    if (is_background(px_at(p, GW, x, y))) return (double)y;
  return (double)GH;
}

/* The same strains undeformed and deformed: 4 m short of mid-span 2 (clear of the
 * zone's outline and of the sensor markers) the girder's lower silhouette moves down
 * by the magnified deflection projected with the camera. */
static void test_deformation(const fixture_t *f, sw_renderer_t *r) {
  const sw_span_model_t *s = &f->m->spans[1];
  sw_render_span_t flat[3];
  for (int i = 0; i < 3; i++)
    flat[i] = (sw_render_span_t){.strain_ue = f->e[i]};
  sw_render_scene_t sc = f->sc;
  sc.magnification = 800; /* fixed: the same for both pictures */
  sc.spans = flat;
  if (draw(r, &sc)) return;
  unsigned char *p0 = rgba_of(r);
  sc.spans = f->spans;
  if (draw(r, &sc)) return;
  unsigned char *p1 = rgba_of(r);
  if (!p0 || !p1) return;
  double x = s->span_m / 2 - 4, w = sw_span_deflection(s, f->u[1], x) * 800;
  /* the silhouette is the lowest projected corner of the section (box of the preset:
   * bottom slab 5.5 m wide at z = 0, top slab 12.0 m wide, its underside at 2.6965 m) */
  const double yz[6][2] = {{-2.75, 0}, {2.75, 0}, {-6, 2.6965}, {6, 2.6965}, {-6, 3.05}, {6, 3.05}};
  double px = 0, low0 = -INFINITY, low1 = -INFINITY, top0 = INFINITY;
  for (int q = 0; q < 6; q++) {
    double qx, qy0, qy1;
    CHECK(sw_renderer_project(r, s, x, yz[q][0], yz[q][1], &qx, &qy0) == SW_OK);
    CHECK(sw_renderer_project(r, s, x, yz[q][0], yz[q][1] - w, &qx, &qy1) == SW_OK);
    if (qy0 > low0) low0 = qy0, px = qx;
    low1 = fmax(low1, qy1);
    top0 = fmin(top0, qy0);
  }
  long col = lround(px - 0.5), from = lround(top0 + 2);
  double m0 = silhouette_row(p0, col, from), m1 = silhouette_row(p1, col, from);
  printf(
      "deformation: span 2 silhouette at x = %.2f m moves %.1f px (camera predicts %.1f px for w = %.2f mm "
      "× 800)\n",
      x, m1 - m0, low1 - low0, w / 800 * 1e3);
  CHECK(low1 - low0 > 8);   /* visibly */
  CHECK_ABS(m0, low0, 1.5); /* where the camera puts it, within the AA edge */
  CHECK_ABS(m1 - m0, low1 - low0, 1.5);
  size_t changed = 0;
  for (size_t k = 0; k < (size_t)GW * GH * 4; k++)
    changed += p0[k] != p1[k];
  CHECK(changed > 1000);
  free(p0);
  free(p1);
}

/* The zone outline is drawn in vermillion where the zone's corner on the soffit is
 * projected, and nowhere near a healthy part of the soffit. */
static void test_zone_outline(const fixture_t *f, sw_renderer_t *r) {
  if (draw(r, &f->sc)) return;
  const sw_render_info_t *in = sw_renderer_info(r);
  const sw_span_model_t *s = &f->m->spans[1];
  unsigned char *p = rgba_of(r);
  if (!p) return;
  double verm[3];
  sw_palette_okabe_ito(6, verm);
  double c = sw_span_local_x(s, f->zone.x_m);
  const double xs[3] = {c - f->zone.length_m / 2, c + f->zone.length_m / 2, 5.0};
  for (int k = 0; k < 3; k++) {
    double w = sw_span_deflection(s, f->u[1], xs[k]) * in->magnification, px, py;
    CHECK(sw_renderer_project(r, s, xs[k], 0, -w, &px, &py) == SW_OK);
    double best = INFINITY;
    for (long dy = -2; dy <= 2; dy++)
      for (long dx = -2; dx <= 2; dx++) {
        long x = lround(px - 0.5) + dx, y = lround(py - 0.5) + dy;
        if (x >= 0 && x < GW && y >= 0 && y < GH) best = fmin(best, rgb_dist(px_at(p, GW, x, y), verm));
      }
    if (k < 2)
      CHECK(best < 40); /* on the outline */
    else
      CHECK(best > 120); /* healthy soffit at x = 5 m */
  }
  free(p);
}

/* One renderer drawing two scenes gives what fresh renderers give. */
static void test_reuse(const fixture_t *f, sw_renderer_t *used) {
  sw_render_scene_t whole = {.model = f->m, .bridge = "reuse"}; /* undeformed, grey, all spans */
  sw_renderer_t *a = renderer(GW, GH), *b = renderer(GW, GH);
  if (!a || !b) goto out;
  if (draw(a, &f->sc) || draw(b, &whole)) goto out;
  unsigned char *ga = rgba_of(a), *wb = rgba_of(b);
  if (draw(used, &whole)) goto out2;
  unsigned char *wu = rgba_of(used);
  if (draw(used, &f->sc)) goto out3;
  unsigned char *gu = rgba_of(used);
  CHECK(ga && gu && memcmp(ga, gu, (size_t)GW * GH * 4) == 0);
  CHECK(wb && wu && memcmp(wb, wu, (size_t)GW * GH * 4) == 0);
  if (ga && gu && wb && wu && (memcmp(ga, gu, (size_t)GW * GH * 4) || memcmp(wb, wu, (size_t)GW * GH * 4))) {
    char path[4][4200];
    const char *name[4] = {"reuse-fresh-a", "reuse-used-a", "reuse-fresh-b", "reuse-used-b"};
    const unsigned char *img[4] = {ga, gu, wb, wu};
    for (int k = 0; k < 4; k++) {
      snprintf(path[k], sizeof path[k], "%s/%s.png", out_dir(), name[k]);
      write_png_plain(path[k], img[k], GW, GH);
    }
    fprintf(stderr, "reuse: images kept: %s %s %s %s\n", path[0], path[1], path[2], path[3]);
  }
  CHECK(ga && wb && memcmp(ga, wb, (size_t)GW * GH * 4) != 0);
  free(gu);
out3:
  free(wu);
out2:
  free(ga);
  free(wb);
out:
  sw_renderer_destroy(a);
  sw_renderer_destroy(b);
}

/* The PNG holds the pixels of the buffer; nothing temporary is left beside it. */
static void test_png(const fixture_t *f, sw_renderer_t *r) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  if (draw(r, &f->sc)) return;
  char path[4200], tmp[4300];
  snprintf(path, sizeof path, "%s/figure.png", out_dir());
  CHECK(sw_render_write_png(&ctx, r, path) == SW_OK);
  CHECK(sw_render_write_png(&ctx, r, path) == SW_OK); /* replaces */
  snprintf(tmp, sizeof tmp, "%s/.figure.png.tmp%ld", out_dir(), (long)getpid());
  CHECK(access(tmp, F_OK) != 0);
  unsigned char *back = NULL, *have = rgba_of(r);
  size_t w = 0, h = 0;
  CHECK(read_png(path, &back, &w, &h) == 0);
  CHECK(w == GW && h == GH);
  if (back && have && w == GW && h == GH) CHECK(memcmp(back, have, (size_t)GW * GH * 4) == 0);
  size_t sw = 0, sh = 0, stride = 0;
  const unsigned char *argb = sw_renderer_pixels(r, &sw, &sh, &stride);
  CHECK(sw == GW && sh == GH && stride >= GW * 4);
  if (argb && have) { /* ARGB32 native: 0xAARRGGBB */
    uint32_t p0;
    memcpy(&p0, argb + 100 * stride + 4 * 200, 4);
    const unsigned char *q = have + (100 * GW + 200) * 4;
    CHECK(p0 == (0xff000000u | (uint32_t)q[0] << 16 | (uint32_t)q[1] << 8 | q[2]));
  }
  free(back);
  free(have);
  remove(path);
}

/* The girder under a train in no library (sw_fig_render): loaded by its axles as
 * measured, where a library train's would be looked up; the measured loads deform
 * it (the same passage with its loads zero does not), and a measured train without
 * axles is refused with its reason. */
static void test_measured_train(const fixture_t *f, sw_renderer_t *r) {
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  const sw_span_model_t *sp = &f->m->spans[1];
  sw_passage_features_t *pf = NULL;
  CHECK_SETUP(sw_features_create(&ctx, sp->n_sensors, 1, &pf), ctx.msg);
  snprintf(pf->passage, sizeof pf->passage, "measured-1");
  snprintf(pf->train, sizeof pf->train, "%s", SW_TRAIN_UNKNOWN);
  pf->speed_mps = 20;
  pf->direction = 1;
  pf->n_axles = 2;
  pf->axle_m[0] = 0, pf->axle_m[1] = 2.5;
  pf->axle_load_N[0] = pf->axle_load_N[1] = 1.0e6;
  pf->ref_pos[0] = 0.55; /* the first axle 0.55 spans in: both axles near mid-span */
  for (size_t j = 0; j < sp->n_sensors; j++) {
    snprintf(pf->sensor[j].id, sizeof pf->sensor[j].id, "%s", sp->sensors[j]->id);
    pf->profile_ue[j] = 50;
  }
  sw_span_assessment_t a;
  memset(&a, 0, sizeof a);
  sw_train_library_t *lib = NULL;
  CHECK_SETUP(sw_train_library_load(&ctx, &lib), ctx.msg);
  CHECK(sw_fig_render(&ctx, NULL, r, f->m, lib, sp, pf, &a, 2.0, "2026-11") == SW_OK);
  unsigned char *p1 = rgba_of(r);
  pf->axle_load_N[0] = pf->axle_load_N[1] = 0;
  CHECK(sw_fig_render(&ctx, NULL, r, f->m, lib, sp, pf, &a, 2.0, "2026-11") == SW_OK);
  unsigned char *p0 = rgba_of(r);
  if (p0 && p1) {
    size_t changed = 0;
    for (size_t k = 0; k < (size_t)GW * GH * 4; k++)
      changed += p0[k] != p1[k];
    printf("measured train: %zu of %d pixel channels change under its measured loads\n", changed,
           GW * GH * 4);
    CHECK(changed > 1000);
  }
  free(p0);
  free(p1);
  pf->n_axles = 0;
  CHECK(sw_fig_render(&ctx, NULL, r, f->m, lib, sp, pf, &a, 2.0, "2026-11") == SW_EDATA);
  CHECK_CONTAINS(ctx.msg, "no axle of its train was measured");
  sw_train_library_destroy(lib);
  sw_features_destroy(pf);
}

int main(void) {
  test_determinism(); /* first: forks before this process creates an OSMesa context */
  sw_ctx_t ctx;
  sw_ctx_init(&ctx);
  CHECK(sw_render_setup_env(&ctx, 2) == SW_OK);
  fixture_t f;
  if (fixture_make(&f) != 0) {
    CHECK(!"fixture");
    return check_summary();
  }
  test_errors(&f);
  sw_renderer_t *r = renderer(GW, GH);
  if (r) {
    test_golden(&f, r);
    test_image_properties(&f, r);
    test_deformation(&f, r);
    test_zone_outline(&f, r);
    test_reuse(&f, r);
    test_png(&f, r);
    test_measured_train(&f, r);
    printf("renderer: %s\n", sw_renderer_info(r)->gl_renderer);
  }
  sw_renderer_destroy(r);
  fixture_free(&f);
  return check_summary();
}
