/* The renderer object: OSMesa context and buffers made once per image size, the
 * entry point of a figure (checks, deflections, magnification, colour range, then
 * GL scene, downsampling and overlay), pixel access and the PNG writer. */
#include <errno.h>
#include <math.h>
#include <png.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "render-private.h"
#include "sw_io.h"
#include "sw_plot.h"

/* OSMesa's largest buffer side (OSMESA_MAX_WIDTH/HEIGHT of Mesa 22 gallium). */
#define SW_RENDER_GL_MAX_PX 16384

sw_status_t sw_render_setup_env(sw_ctx_t *ctx, int threads) {
  if (threads < 0 || threads > SW_RENDER_THREADS_MAX)
    return sw_fail(ctx, SW_EUSAGE, "render threads: %d is out of range, expected 0 to %d", threads,
                   SW_RENDER_THREADS_MAX);
  char buf[16];
  snprintf(buf, sizeof buf, "%d", threads);
  /* setenv is POSIX.1-2001; declared by <stdlib.h> under _POSIX_C_SOURCE */
  if (setenv("GALLIUM_DRIVER", "llvmpipe", 1) != 0 || setenv("LP_NUM_THREADS", buf, 1) != 0)
    return sw_fail(ctx, SW_ESOFTWARE, "cannot set GALLIUM_DRIVER/LP_NUM_THREADS: %s", strerror(errno));
  return SW_OK;
}

void sw_render_opts_default(sw_render_opts_t *o) {
  memset(o, 0, sizeof *o);
  o->supersample = 3;
  o->azimuth_deg = 32;
  o->elevation_deg = -26;
  o->fov_deg = 24;
  o->ambient = 0.40;
  o->diffuse = 0.80;
  o->font = "DejaVu Sans";
  o->font_px = 0;
}

static sw_status_t check_opts(sw_ctx_t *ctx, const sw_render_opts_t *o) {
  if (o->supersample < 1 || o->supersample > 4)
    return sw_fail(ctx, SW_EUSAGE, "render: supersample %u is out of range, expected 1 to 4", o->supersample);
  if (!(fabs(o->azimuth_deg) <= 89))
    return sw_fail(ctx, SW_EUSAGE, "render: azimuth %g° is out of range, expected -89 to 89", o->azimuth_deg);
  if (!(fabs(o->elevation_deg) <= 80))
    return sw_fail(ctx, SW_EUSAGE, "render: elevation %g° is out of range, expected -80 to 80",
                   o->elevation_deg);
  if (!(o->fov_deg >= 1 && o->fov_deg <= 120))
    return sw_fail(ctx, SW_EUSAGE, "render: field of view %g° is out of range, expected 1 to 120",
                   o->fov_deg);
  if (!(o->ambient >= 0 && o->ambient <= 1) || !(o->diffuse >= 0 && o->diffuse <= 1))
    return sw_fail(ctx, SW_EUSAGE, "render: ambient %g and diffuse %g light must be in [0, 1]", o->ambient,
                   o->diffuse);
  if (!o->font || !o->font[0] || strlen(o->font) >= 128)
    return sw_fail(ctx, SW_EUSAGE, "render: font family must be a non-empty name shorter than 128 bytes");
  if (!(o->font_px >= 0 && o->font_px <= 1000))
    return sw_fail(ctx, SW_EUSAGE, "render: font size %g px is out of range, expected 0 (automatic) to 1000",
                   o->font_px);
  return SW_OK;
}

sw_status_t sw_renderer_create(sw_ctx_t *ctx, size_t w_px, size_t h_px, const sw_render_opts_t *opts,
                               sw_renderer_t **out) {
  *out = NULL;
  sw_render_opts_t def;
  sw_render_opts_default(&def);
  if (!opts) opts = &def;
  sw_status_t st = check_opts(ctx, opts);
  if (st) return st;
  if (w_px == 0 || h_px == 0)
    return sw_fail(ctx, SW_EUSAGE, "render: image size %zu × %zu px, expected both at least 1", w_px, h_px);
  size_t ss = opts->supersample;
  if (w_px > SW_RENDER_GL_MAX_PX / ss || h_px > SW_RENDER_GL_MAX_PX / ss)
    return sw_fail(ctx, SW_EUSAGE,
                   "render: image size %zu × %zu px at supersampling %zu exceeds OSMesa's %d px buffer side",
                   w_px, h_px, ss, SW_RENDER_GL_MAX_PX);
  /* An unknown GALLIUM_DRIVER makes Mesa crash inside context creation: refuse first. */
  const char *drv = getenv("GALLIUM_DRIVER");
  if (drv && strcmp(drv, "llvmpipe") != 0 && strcmp(drv, "softpipe") != 0)
    return sw_fail(ctx, SW_EUNAVAILABLE,
                   "render: GALLIUM_DRIVER=%s is not a driver OSMesa has; expected llvmpipe "
                   "(main sets it with sw_render_setup_env)",
                   drv);

  sw_renderer_t *r = sw_calloc(ctx, 1, sizeof *r);
  if (!r) return SW_ENOMEM;
  r->w = w_px;
  r->h = h_px;
  r->ss = ss;
  r->W = w_px * ss;
  r->H = h_px * ss;
  r->opts = *opts;
  snprintf(r->font, sizeof r->font, "%s", opts->font);
  r->opts.font = r->font;
  r->font_px = opts->font_px > 0 ? opts->font_px : fmax(10.0, (double)h_px / 48.0);

  r->glbuf = sw_calloc(ctx, r->W * r->H, 4);
  int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, (int)w_px);
  if (stride <= 0) {
    sw_renderer_destroy(r);
    return sw_fail(ctx, SW_EUSAGE, "render: image width %zu px is too large for Cairo", w_px);
  }
  r->stride = (size_t)stride;
  r->img = sw_calloc(ctx, h_px, r->stride);
  r->rgb = sw_calloc(ctx, w_px * h_px, 3);
  if (!r->glbuf || !r->img || !r->rgb) {
    sw_renderer_destroy(r);
    return SW_ENOMEM;
  }

  const int attr[] = {OSMESA_FORMAT,
                      OSMESA_RGBA,
                      OSMESA_DEPTH_BITS,
                      24,
                      OSMESA_STENCIL_BITS,
                      0,
                      OSMESA_PROFILE,
                      OSMESA_COMPAT_PROFILE,
                      0};
  r->gl = OSMesaCreateContextAttribs(attr, NULL);
  if (!r->gl) {
    sw_renderer_destroy(r);
    return sw_fail(ctx, SW_EUNAVAILABLE,
                   "render: OSMesa cannot create an RGBA context with a 24-bit depth buffer "
                   "(is Mesa's llvmpipe installed? GALLIUM_DRIVER=%s)",
                   drv ? drv : sw_msg("(unset)"));
  }
  if (!OSMesaMakeCurrent(r->gl, r->glbuf, GL_UNSIGNED_BYTE, (GLsizei)r->W, (GLsizei)r->H)) {
    sw_renderer_destroy(r);
    return sw_fail(ctx, SW_EUNAVAILABLE, "render: OSMesa cannot bind its context to a %zu × %zu buffer", r->W,
                   r->H);
  }
  const char *gl_name = (const char *)glGetString(GL_RENDERER);
  snprintf(r->info.gl_renderer, sizeof r->info.gl_renderer, "%s", gl_name ? gl_name : "unknown");

  r->surf = cairo_image_surface_create_for_data(r->img, CAIRO_FORMAT_ARGB32, (int)w_px, (int)h_px, stride);
  if (cairo_surface_status(r->surf) != CAIRO_STATUS_SUCCESS) {
    sw_status_t e = sw_fail(ctx, SW_ENOMEM, "render: cannot make the Cairo surface: %s",
                            cairo_status_to_string(cairo_surface_status(r->surf)));
    sw_renderer_destroy(r);
    return e;
  }
  /* A font map of our own rather than Pango's process-wide default (no global state
   * here); text without hinting so glyphs do not depend on the user's fontconfig. */
  r->fontmap = pango_cairo_font_map_new();
  /* Pango's resolution (sizes are absolute pixels) and rounded glyph positions */
  r->pctx = sw_plot_text_context(r->fontmap, 0, CAIRO_ANTIALIAS_GRAY, true);
  if (!r->pctx) {
    sw_renderer_destroy(r);
    return sw_fail(ctx, SW_EUNAVAILABLE, "render: Pango cannot make a font map");
  }
  r->layout = pango_layout_new(r->pctx);
  *out = r;
  return SW_OK;
}

void sw_renderer_destroy(sw_renderer_t *r) {
  if (!r) return;
  if (r->layout) g_object_unref(r->layout);
  if (r->pctx) g_object_unref(r->pctx);
  if (r->fontmap) g_object_unref(r->fontmap);
  if (r->surf) cairo_surface_destroy(r->surf);
  if (r->gl) OSMesaDestroyContext(r->gl);
  free(r->glbuf);
  free(r->img);
  free(r->rgb);
  free(r->work);
  free(r->offs);
  free(r->tri);
  free(r->lin);
  free(r);
}

/* Rounds a positive factor to the nearest of 1, 2, 5 × 10^k on a log scale. */
static double nice_125(double x) {
  double e = floor(log10(x));
  double best = 0, best_d = INFINITY;
  for (int k = -1; k <= 1; k++) {
    static const double m[3] = {1, 2, 5};
    for (int j = 0; j < 3; j++) {
      double c = m[j] * pow(10.0, e + k);
      double d = fabs(log(c / x));
      if (d < best_d) best_d = d, best = c;
    }
  }
  return best;
}

static void format_factor(char *buf, size_t n, double f) {
  if (f >= 1 && f < 1e9 && f == floor(f))
    snprintf(buf, n, "%.0f", f);
  else
    snprintf(buf, n, "%.3g", f);
}

sw_status_t sw_renderer_draw(sw_ctx_t *ctx, sw_renderer_t *r, const sw_render_scene_t *sc) {
  r->info.drawn = false; /* until this figure is complete */
  if (!sc || !sc->model || !sc->model->cfg)
    return sw_fail(ctx, SW_EUSAGE, "render: the scene has no bridge model");
  const sw_bridge_model_t *m = sc->model;
  if (m->n_spans == 0) return sw_fail(ctx, SW_EUSAGE, "render: the bridge model has no spans");
  if (!(isfinite(sc->magnification) && sc->magnification >= 0))
    return sw_fail(ctx, SW_EUSAGE, "render: magnification %g, expected a finite factor > 0 or 0 (automatic)",
                   sc->magnification);
  if (sc->strain_range_given &&
      !(isfinite(sc->strain_min_ue) && isfinite(sc->strain_max_ue) && sc->strain_min_ue < sc->strain_max_ue))
    return sw_fail(ctx, SW_EUSAGE, "render: strain range %g to %g µε, expected finite and min < max",
                   sc->strain_min_ue, sc->strain_max_ue);
  if (sc->focus_span > m->n_spans)
    return sw_fail(ctx, SW_EUSAGE, "render: focus span %u, the bridge has spans 1 to %zu", sc->focus_span,
                   m->n_spans);
  for (size_t k = 0; k < sc->n_damage; k++)
    if (sc->damage[k].span < 1 || sc->damage[k].span > m->n_spans)
      return sw_fail(ctx, SW_EUSAGE, "render: damage zone %zu is on span %u, the bridge has spans 1 to %zu",
                     k + 1, sc->damage[k].span, m->n_spans);
  sw_status_t st = render_section_build(ctx, &m->cfg->bridge.section, &r->sec);
  if (st) return st;

  /* scratch: deflection w and colour parameter t per node, plus the span offsets */
  size_t total = 0;
  for (size_t i = 0; i < m->n_spans; i++)
    total += m->spans[i].n_nodes;
  if (2 * total > r->work_n) {
    double *p = sw_realloc(ctx, r->work, 2 * total, sizeof *p);
    if (!p) return SW_ENOMEM;
    r->work = p;
    r->work_n = 2 * total;
  }
  if (m->n_spans > r->offs_n) {
    size_t *p = sw_realloc(ctx, r->offs, m->n_spans, sizeof *p);
    if (!p) return SW_ENOMEM;
    r->offs = p;
    r->offs_n = m->n_spans;
  }
  double *w = r->work, *t = r->work + total;
  size_t *off = r->offs;

  double peak = 0, smin = INFINITY, smax = -INFINITY;
  bool any_strain = false;
  size_t o = 0;
  for (size_t i = 0; i < m->n_spans; i++) {
    const sw_span_model_t *s = &m->spans[i];
    const sw_render_span_t *rs = sc->spans ? &sc->spans[i] : NULL;
    off[i] = o;
    for (size_t j = 0; j < s->n_nodes; j++) {
      double wj = 0;
      if (rs && rs->u)
        wj = sw_span_deflection(s, rs->u, s->x_node[j]);
      else if (rs && rs->w_node_m)
        wj = rs->w_node_m[j];
      if (!isfinite(wj))
        return sw_fail(ctx, SW_EDATA, "render: span %u, node %zu (x = %g m): deflection is %g", s->number, j,
                       s->x_node[j], wj);
      w[o + j] = wj;
      peak = fmax(peak, fabs(wj));
      double e = NAN;
      if (rs && rs->strain_ue) {
        e = rs->strain_ue[j];
        if (!isfinite(e))
          return sw_fail(ctx, SW_EDATA, "render: span %u, node %zu (x = %g m): strain is %g µε", s->number, j,
                         s->x_node[j], e);
        any_strain = true;
        smin = fmin(smin, e);
        smax = fmax(smax, e);
      }
      t[o + j] = e;
    }
    o += s->n_nodes;
  }

  sw_render_info_t *in = &r->info;
  in->peak_deflection_m = peak;
  double mag = sc->magnification;
  if (mag == 0) mag = peak > 0 ? nice_125(r->sec.depth_m / 20.0 / peak) : 1.0;
  in->magnification = mag;
  char fb[32];
  format_factor(fb, sizeof fb, mag);
  snprintf(in->magnification_label, sizeof in->magnification_label, sw_tr(sc->tr, "deflection × %s"), fb);

  in->has_colorbar = any_strain;
  in->n_ticks = 0;
  if (any_strain) {
    double lo = smin, hi = smax;
    if (sc->strain_range_given) {
      lo = sc->strain_min_ue;
      hi = sc->strain_max_ue;
    } else if (!(hi > lo)) {
      lo -= 0.5;
      hi += 0.5;
    }
    in->strain_min_ue = lo;
    in->strain_max_ue = hi;
    for (size_t k = 0; k < total; k++)
      if (!isnan(t[k])) t[k] = fmin(1.0, fmax(0.0, (t[k] - lo) / (hi - lo)));
    render_ticks(lo, hi, in);
  } else {
    in->strain_min_ue = in->strain_max_ue = 0;
  }
  for (size_t k = 0; k < total; k++)
    w[k] *= mag;

  /* title: "Bridge X · span N · period P" */
  const char *bridge = sc->bridge ? sc->bridge : (m->name ? m->name : "");
  int n = snprintf(in->title, sizeof in->title, sw_tr(sc->tr, "Bridge %s"), bridge);
  if (sc->span && n >= 0 && (size_t)n < sizeof in->title)
    n += snprintf(in->title + n, sizeof in->title - (size_t)n, sw_tr(sc->tr, " · span %s"), sc->span);
  if (sc->period && n >= 0 && (size_t)n < sizeof in->title)
    snprintf(in->title + n, sizeof in->title - (size_t)n, sw_tr(sc->tr, " · period %s"), sc->period);

  st = render_scene_gl(ctx, r, sc, w, t, off);
  if (st) return st;

  /* box filter: mean of each ss × ss block, rounded, into the Cairo image */
  size_t ss = r->ss, nn = ss * ss;
  for (size_t y = 0; y < r->h; y++) {
    uint32_t *dst = (uint32_t *)(void *)(r->img + y * r->stride);
    for (size_t x = 0; x < r->w; x++) {
      unsigned sum[3] = {0, 0, 0};
      for (size_t j = 0; j < ss; j++) {
        const unsigned char *p = r->glbuf + ((y * ss + j) * r->W + x * ss) * 4;
        for (size_t i = 0; i < ss; i++, p += 4)
          sum[0] += p[0], sum[1] += p[1], sum[2] += p[2];
      }
      uint32_t R = (uint32_t)((sum[0] + nn / 2) / nn), G = (uint32_t)((sum[1] + nn / 2) / nn),
               B = (uint32_t)((sum[2] + nn / 2) / nn);
      dst[x] = 0xff000000u | R << 16 | G << 8 | B;
    }
  }
  cairo_surface_mark_dirty(r->surf);

  bool any_zone = sc->n_damage > 0 || m->cfg->damage_count > 0;
  bool any_sensor = !sc->hide_sensors && m->n_sensors > 0;
  render_overlay(r, sc, any_zone, any_sensor);
  cairo_surface_flush(r->surf);
  in->drawn = true;
  return SW_OK;
}

const sw_render_info_t *sw_renderer_info(const sw_renderer_t *r) { return &r->info; }

bool render_project_world(const sw_renderer_t *r, double X, double Y, double Z, double *px, double *py) {
  double p[4] = {X, Y, Z, 1}, e[4], c[4];
  for (int i = 0; i < 4; i++)
    e[i] = r->view[i] * p[0] + r->view[4 + i] * p[1] + r->view[8 + i] * p[2] + r->view[12 + i];
  for (int i = 0; i < 4; i++)
    c[i] = r->proj[i] * e[0] + r->proj[4 + i] * e[1] + r->proj[8 + i] * e[2] + r->proj[12 + i] * e[3];
  if (!(c[3] > 0)) return false;
  const sw_render_layout_t *l = &r->lay;
  *px = l->view_x + (c[0] / c[3] + 1) / 2 * l->view_w;
  *py = l->view_y + (1 - c[1] / c[3]) / 2 * l->view_h;
  return true;
}

sw_status_t sw_renderer_project(const sw_renderer_t *r, const sw_span_model_t *s, double x_m, double y_m,
                                double z_m, double *px, double *py) {
  if (!r->info.drawn) return sw_fail(NULL, SW_EUSAGE, "render: nothing drawn yet");
  if (!render_project_world(r, s->line_start_m + x_m, y_m, z_m, px, py)) return SW_EUSAGE;
  return SW_OK;
}

const unsigned char *sw_renderer_pixels(const sw_renderer_t *r, size_t *w, size_t *h, size_t *stride) {
  if (w) *w = r->w;
  if (h) *h = r->h;
  if (stride) *stride = r->stride;
  return r->img;
}

void sw_renderer_copy_rgba(const sw_renderer_t *r, unsigned char *rgba) {
  for (size_t y = 0; y < r->h; y++) {
    const uint32_t *src = (const uint32_t *)(const void *)(r->img + y * r->stride);
    for (size_t x = 0; x < r->w; x++, rgba += 4) {
      uint32_t p = src[x];
      rgba[0] = (unsigned char)(p >> 16);
      rgba[1] = (unsigned char)(p >> 8);
      rgba[2] = (unsigned char)p;
      rgba[3] = (unsigned char)(p >> 24);
    }
  }
}

sw_status_t sw_render_write_png(sw_ctx_t *ctx, const sw_renderer_t *r, const char *path) {
  if (!r->info.drawn) return sw_fail(ctx, SW_EUSAGE, "%s: nothing has been drawn to write", path);
  unsigned char *q = r->rgb;
  for (size_t y = 0; y < r->h; y++) {
    const uint32_t *src = (const uint32_t *)(const void *)(r->img + y * r->stride);
    for (size_t x = 0; x < r->w; x++, q += 3) {
      uint32_t p = src[x];
      q[0] = (unsigned char)(p >> 16);
      q[1] = (unsigned char)(p >> 8);
      q[2] = (unsigned char)p;
    }
  }
  sw_file_tmp_t af;
  sw_status_t st = sw_file_tmp_open(ctx, path, &af);
  if (st) return st;
  png_image im;
  memset(&im, 0, sizeof im);
  im.version = PNG_IMAGE_VERSION;
  im.width = (png_uint_32)r->w;
  im.height = (png_uint_32)r->h;
  im.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_stdio(&im, af.f, 0, r->rgb, (png_int_32)(r->w * 3), NULL)) {
    st = sw_fail(ctx, SW_EIO, "%s: cannot write the PNG: %s", path, im.message);
    png_image_free(&im);
    sw_file_tmp_abort(&af);
    return st;
  }
  png_image_free(&im);
  st = sw_file_tmp_commit(ctx, &af);
  sw_file_tmp_abort(&af);
  return st;
}
