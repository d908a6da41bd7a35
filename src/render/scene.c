/* The GL part of a figure: the box section extruded along every deformed girder,
 * bearings, piers and abutments, sensor markers and degradation-zone outlines, lit
 * by one directional light plus ambient, seen by an oblique camera from below. */
#include <math.h>
#include <string.h>

#include "render-private.h"
#include "sw_plot.h"

/* Substructure proportions, as fractions of the girder depth D (drawn for context, not
 * from the configuration, which models the girders only): bearings 0.25 D square and
 * 0.08 D tall, pier caps 0.5 D tall, columns 0.75 D thick; piers and abutment walls
 * run down out of the picture, whose frame is fitted to the girders, the caps and
 * FIT_BELOW D of the columns (a view up at a viaduct). */
#define BEARING_L 0.25
#define BEARING_H 0.08
#define CAP_H 0.5
#define CAP_OVER 0.35 /* cap beyond the bearings, along the line */
#define PIER_H 4.0    /* first guess; extended to the frame */
#define COLUMN_T 0.75 /* column thickness along the line */
#define FIT_BELOW 0.9
#define ABUT_L 0.8
#define BACKWALL_T 0.3
#define SENSOR_L 0.3     /* m: marker length and width */
#define SENSOR_H 0.03    /* of D */
#define OUTLINE_GAP 0.01 /* of D: outlines sit this far off the surface */

static const double GREY_CONCRETE[3] = {0.74, 0.74, 0.72};
static const double GREY_BEARING[3] = {0.30, 0.30, 0.32};
static const double GREY_NOSTRAIN[3] = {0.80, 0.80, 0.80};

sw_status_t render_section_build(sw_ctx_t *ctx, const sw_cfg_section_t *cfg, sw_render_section_t *sec) {
  memset(sec, 0, sizeof *sec);
  if (cfg->plates_count == 0) return sw_fail(ctx, SW_ECONFIG, "render: the section has no plates");
  double bottom_w = 0, web_w = 0, soffit = INFINITY, depth = -INFINITY, web_top = -INFINITY, top_w = 0;
  for (unsigned i = 0; i < cfg->plates_count; i++) {
    const sw_cfg_plate_t *p = &cfg->plates[i];
    soffit = fmin(soffit, p->z_m - p->thickness_m / 2);
    depth = fmax(depth, p->z_m + p->thickness_m / 2);
    top_w = fmax(top_w, p->width_m);
    if (p->role == SW_PLATE_BOTTOM) bottom_w = fmax(bottom_w, p->width_m);
    if (p->role == SW_PLATE_WEB)
      web_w = fmax(web_w, p->width_m), web_top = fmax(web_top, p->z_m + p->thickness_m / 2);
  }
  if (bottom_w == 0) bottom_w = top_w;
  for (unsigned i = 0; i < cfg->plates_count && sec->n_rect + 2 <= SW_RENDER_RECTS_MAX; i++) {
    const sw_cfg_plate_t *p = &cfg->plates[i];
    double z0 = p->z_m - p->thickness_m / 2, z1 = p->z_m + p->thickness_m / 2;
    if (p->role == SW_PLATE_WEB && bottom_w > p->width_m) {
      /* the webs (summed width in the configuration) at the edges of the bottom slab */
      double b = p->width_m / 2;
      sec->rect[sec->n_rect++] = (sw_render_rect_t){-bottom_w / 2, -bottom_w / 2 + b, z0, z1};
      sec->rect[sec->n_rect++] = (sw_render_rect_t){bottom_w / 2 - b, bottom_w / 2, z0, z1};
    } else {
      sec->rect[sec->n_rect++] = (sw_render_rect_t){-p->width_m / 2, p->width_m / 2, z0, z1};
    }
  }
  sec->depth_m = depth - soffit;
  sec->soffit_m = soffit;
  sec->bottom_w_m = bottom_w;
  sec->web_top_m = web_w > 0 ? web_top : depth;
  sec->top_w_m = top_w;
  if (!(sec->depth_m > 0) || !(bottom_w > 0))
    return sw_fail(ctx, SW_ECONFIG, "render: the section's plates have no extent (depth %g m, width %g m)",
                   sec->depth_m, bottom_w);
  return SW_OK;
}

/* ---- camera ---- */

static void look_at(const double eye[3], const double at[3], double M[16]) {
  double f[3] = {at[0] - eye[0], at[1] - eye[1], at[2] - eye[2]};
  double fl = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (int i = 0; i < 3; i++)
    f[i] /= fl;
  const double up[3] = {0, 0, 1};
  double s[3] = {f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]};
  double sl = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  for (int i = 0; i < 3; i++)
    s[i] /= sl;
  double u[3] = {s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]};
  memset(M, 0, 16 * sizeof *M);
  for (int i = 0; i < 3; i++) {
    M[4 * i + 0] = s[i];
    M[4 * i + 1] = u[i];
    M[4 * i + 2] = -f[i];
  }
  M[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
  M[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
  M[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
  M[15] = 1;
}

/* glFrustum's matrix (OpenGL 2.1 reference, glFrustum). */
static void frustum(double l, double r, double b, double t, double n, double f, double M[16]) {
  memset(M, 0, 16 * sizeof *M);
  M[0] = 2 * n / (r - l);
  M[5] = 2 * n / (t - b);
  M[8] = (r + l) / (r - l);
  M[9] = (t + b) / (t - b);
  M[10] = -(f + n) / (f - n);
  M[11] = -1;
  M[14] = -2 * f * n / (f - n);
}

/* Substructure blocks of the bridge (piers, abutments), shared by the camera fit and
 * the drawing. */
typedef struct block {
  double x0, x1, y0, y1, z0, z1;
  int kind; /* 0 box, 1 rounded column */
} block_t;

#define BLOCKS_MAX(n_spans) (2 * (n_spans) + 4)

static size_t substructure(const sw_bridge_model_t *m, const sw_render_section_t *sec, block_t *b) {
  double D = sec->depth_m, z_seat = sec->soffit_m - BEARING_H * D, z_ground = sec->soffit_m - PIER_H * D;
  double half_cap = sec->bottom_w_m / 2 + 0.3 * D, gap = m->cfg->bridge.joint_gap_m;
  size_t n = 0;
  for (size_t i = 0; i + 1 < m->n_spans; i++) {
    const sw_span_model_t *a = &m->spans[i], *c = &m->spans[i + 1];
    double xa = a->line_start_m + a->span_m, xc = c->line_start_m, xm = (xa + xc) / 2;
    double h = BEARING_L * D / 2 + CAP_OVER * D;
    b[n++] =
        (block_t){fmin(xa, xc) - h, fmax(xa, xc) + h, -half_cap, half_cap, z_seat - CAP_H * D, z_seat, 0};
    double t = COLUMN_T * D / 2, wcol = sec->bottom_w_m / 2 + 0.05 * D;
    b[n++] = (block_t){xm - t, xm + t, -wcol, wcol, z_ground, z_seat - CAP_H * D, 1};
  }
  /* abutments: a wall under the end bearings and a backwall behind the girder end */
  const sw_span_model_t *f = &m->spans[0], *l = &m->spans[m->n_spans - 1];
  double half_w = sec->top_w_m / 2, top = sec->soffit_m + sec->depth_m;
  double g0 = f->line_start_m - f->overhang_start_m - gap,
         x0b = f->line_start_m + BEARING_L * D / 2 + CAP_OVER * D;
  b[n++] = (block_t){fmin(g0 - ABUT_L * D, x0b - ABUT_L * D), x0b, -half_w, half_w, z_ground, z_seat, 0};
  b[n++] = (block_t){g0 - BACKWALL_T * D, g0, -half_w, half_w, z_seat, top, 0};
  double g1 = l->line_start_m + l->span_m + l->overhang_end_m + gap;
  double x1b = l->line_start_m + l->span_m - BEARING_L * D / 2 - CAP_OVER * D;
  b[n++] = (block_t){x1b, fmax(g1 + ABUT_L * D, x1b + ABUT_L * D), -half_w, half_w, z_ground, z_seat, 0};
  b[n++] = (block_t){g1, g1 + BACKWALL_T * D, -half_w, half_w, z_seat, top, 0};
  return n;
}

/* Box k of the camera fit: the substructure blocks (k < nb, piers cut FIT_BELOW D under
 * the caps), then the girders; with a focus span only what lies along it. */
static bool fit_box(const sw_renderer_t *r, const block_t *blocks, size_t nb, const sw_bridge_model_t *m,
                    unsigned focus, size_t k, double lo[3], double hi[3]) {
  const sw_render_section_t *sec = &r->sec;
  double D = sec->depth_m, z_fit = sec->soffit_m - (BEARING_H + CAP_H + FIT_BELOW) * D;
  double fx0 = -INFINITY, fx1 = INFINITY;
  if (focus) {
    const sw_span_model_t *s = &m->spans[focus - 1];
    fx0 = s->line_start_m - s->overhang_start_m - D;
    fx1 = s->line_start_m + s->span_m + s->overhang_end_m + D;
  }
  if (k < nb) {
    const block_t *b = &blocks[k];
    if (b->x1 < fx0 || b->x0 > fx1) return false;
    lo[0] = b->x0, hi[0] = b->x1, lo[1] = b->y0, hi[1] = b->y1, lo[2] = fmax(b->z0, z_fit), hi[2] = b->z1;
  } else {
    const sw_span_model_t *s = &m->spans[k - nb];
    if (focus && s->number != focus) return false;
    lo[0] = s->line_start_m - s->overhang_start_m, hi[0] = s->line_start_m + s->span_m + s->overhang_end_m;
    lo[1] = -sec->top_w_m / 2, hi[1] = sec->top_w_m / 2;
    lo[2] = sec->soffit_m, hi[2] = sec->soffit_m + D;
  }
  lo[0] = fmax(lo[0], fx0), hi[0] = fmin(hi[0], fx1);
  return true;
}

static void to_eye(const double V[16], const double p[3], double ev[3]) {
  for (int i = 0; i < 3; i++)
    ev[i] = V[i] * p[0] + V[4 + i] * p[1] + V[8 + i] * p[2] + V[12 + i];
}

/* Places the camera: direction from the options, distance from the size of what it
 * frames, frustum fitted exactly to the undeformed bridge so deformation does not move
 * the camera (the tests rely on it); then lengthens piers and abutment walls until the
 * frame cuts them. */
static void camera(sw_renderer_t *r, block_t *blocks, size_t nb, const sw_bridge_model_t *m, unsigned focus) {
  const double deg = SW_PI / 180;
  const sw_render_section_t *sec = &r->sec;
  double a = r->opts.azimuth_deg * deg, e = r->opts.elevation_deg * deg;
  double c[3] = {-sin(a) * cos(e), -cos(a) * cos(e), sin(e)};
  double blo[3] = {INFINITY, INFINITY, INFINITY}, bhi[3] = {-INFINITY, -INFINITY, -INFINITY}, lo[3], hi[3];
  size_t nbox = nb + m->n_spans;
  for (size_t k = 0; k < nbox; k++)
    if (fit_box(r, blocks, nb, m, focus, k, lo, hi))
      for (int i = 0; i < 3; i++)
        blo[i] = fmin(blo[i], lo[i]), bhi[i] = fmax(bhi[i], hi[i]);
  double at[3], diag = 0;
  for (int i = 0; i < 3; i++) {
    at[i] = (blo[i] + bhi[i]) / 2;
    diag += (bhi[i] - blo[i]) * (bhi[i] - blo[i]);
  }
  diag = sqrt(diag);
  double dist = 0.5 * diag / tan(r->opts.fov_deg * deg / 2);
  double eye[3] = {at[0] + dist * c[0], at[1] + dist * c[1], at[2] + dist * c[2]};
  look_at(eye, at, r->view);

  /* extent of the fitted corners on the plane z_eye = -1 */
  double umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY, zn = INFINITY, zf = 0;
  for (size_t k = 0; k < nbox; k++) {
    if (!fit_box(r, blocks, nb, m, focus, k, lo, hi)) continue;
    for (int q = 0; q < 8; q++) {
      double p[3] = {q & 1 ? hi[0] : lo[0], q & 2 ? hi[1] : lo[1], q & 4 ? hi[2] : lo[2]}, ev[3];
      to_eye(r->view, p, ev);
      double d = -ev[2];
      umin = fmin(umin, ev[0] / d), umax = fmax(umax, ev[0] / d);
      vmin = fmin(vmin, ev[1] / d), vmax = fmax(vmax, ev[1] / d);
      zn = fmin(zn, d), zf = fmax(zf, d);
    }
  }
  const sw_render_layout_t *L = &r->lay;
  double aspect = L->view_w / L->view_h, du = umax - umin, dv = vmax - vmin;
  if (du / dv > aspect) {
    /* room to spare below: the bridge stays at the top, the piers run down out of it */
    vmin -= du / aspect - dv;
  } else {
    double g = (dv * aspect - du) / 2;
    umin -= g, umax += g;
  }
  double n = 0.5 * zn, f = 4.0 * zf;
  frustum(n * umin, n * umax, n * vmin, n * vmax, n, f, r->proj);

  /* piers and abutments down to where the frame cuts them (v below vmin) */
  double z_fit = sec->soffit_m - (BEARING_H + CAP_H + FIT_BELOW) * sec->depth_m;
  for (size_t k = 0; k < nb; k++) {
    block_t *b = &blocks[k];
    if (b->z0 > z_fit) continue;
    double z = z_fit;
    for (int it = 0; it < 200; it++, z -= sec->depth_m) {
      bool below = true;
      for (int q = 0; q < 4; q++) {
        double p[3] = {q & 1 ? b->x1 : b->x0, q & 2 ? b->y1 : b->y0, z}, ev[3];
        to_eye(r->view, p, ev);
        if (!(ev[2] < 0) || ev[1] / -ev[2] > vmin) below = false;
      }
      if (below) break;
    }
    b->z0 = z;
  }
}

/* ---- drawing ----
 * Geometry is collected into vertex arrays and drawn with one glDrawArrays per kind.
 * Drawn with glBegin/glEnd, the same figure came out with a handful of pixels changed
 * from one draw to the next in one context (Mesa 22.3 llvmpipe; the changes did not
 * follow a period, as if they came from where the immediate-mode buffer wraps), so a
 * reused renderer did not repeat a fresh one's bytes; with arrays it does. */

typedef struct em {
  sw_renderer_t *r;
  int mode; /* EM_QUADS: 4 vertices make two triangles; EM_LOOP: a closed polyline */
  GLfloat n[3], c[3];
  sw_render_vertex_t q[4], first, prev;
  size_t nq;
  bool oom;
} em_t;

enum { EM_QUADS, EM_LOOP };

static void em_push(em_t *e, sw_render_vertex_t **buf, size_t *n, size_t *cap, const sw_render_vertex_t *v) {
  if (e->oom) return;
  if (*n == *cap) {
    size_t nc = *cap ? 2 * *cap : 4096;
    sw_render_vertex_t *p = sw_realloc(NULL, *buf, nc, sizeof *p);
    if (!p) {
      e->oom = true;
      return;
    }
    *buf = p, *cap = nc;
  }
  (*buf)[(*n)++] = *v;
}

static void em_begin(em_t *e, int mode) { e->mode = mode, e->nq = 0; }
static void em_color(em_t *e, const double rgb[3]) {
  for (int i = 0; i < 3; i++)
    e->c[i] = (GLfloat)rgb[i];
}
static void em_normal(em_t *e, double x, double y, double z) {
  e->n[0] = (GLfloat)x, e->n[1] = (GLfloat)y, e->n[2] = (GLfloat)z;
}
static void em_vertex(em_t *e, double x, double y, double z) {
  sw_render_vertex_t v = {
      {(GLfloat)x, (GLfloat)y, (GLfloat)z}, {e->n[0], e->n[1], e->n[2]}, {e->c[0], e->c[1], e->c[2]}};
  sw_renderer_t *r = e->r;
  if (e->mode == EM_QUADS) {
    e->q[e->nq++] = v;
    if (e->nq == 4) {
      const int idx[6] = {0, 1, 2, 0, 2, 3};
      for (int k = 0; k < 6; k++)
        em_push(e, &r->tri, &r->n_tri, &r->cap_tri, &e->q[idx[k]]);
      e->nq = 0;
    }
  } else {
    if (e->nq++ == 0)
      e->first = v;
    else
      em_push(e, &r->lin, &r->n_lin, &r->cap_lin, &e->prev), em_push(e, &r->lin, &r->n_lin, &r->cap_lin, &v);
    e->prev = v;
  }
}
static void em_end(em_t *e) {
  sw_renderer_t *r = e->r;
  if (e->mode == EM_LOOP && e->nq > 1)
    em_push(e, &r->lin, &r->n_lin, &r->cap_lin, &e->prev),
        em_push(e, &r->lin, &r->n_lin, &r->cap_lin, &e->first);
  e->nq = 0;
}

static void colour_of(double t, double rgb[3]) {
  if (isnan(t))
    memcpy(rgb, GREY_NOSTRAIN, sizeof GREY_NOSTRAIN);
  else
    sw_colormap(SW_COLORMAP_VIRIDIS, t, rgb);
}

static void box(em_t *e, double x0, double x1, double y0, double y1, double z0, double z1,
                const double rgb[3]) {
  em_color(e, rgb);
  em_begin(e, EM_QUADS);
  em_normal(e, 0, 0, -1);
  em_vertex(e, x0, y0, z0), em_vertex(e, x1, y0, z0), em_vertex(e, x1, y1, z0), em_vertex(e, x0, y1, z0);
  em_normal(e, 0, 0, 1);
  em_vertex(e, x0, y0, z1), em_vertex(e, x0, y1, z1), em_vertex(e, x1, y1, z1), em_vertex(e, x1, y0, z1);
  em_normal(e, 0, -1, 0);
  em_vertex(e, x0, y0, z0), em_vertex(e, x0, y0, z1), em_vertex(e, x1, y0, z1), em_vertex(e, x1, y0, z0);
  em_normal(e, 0, 1, 0);
  em_vertex(e, x0, y1, z0), em_vertex(e, x1, y1, z0), em_vertex(e, x1, y1, z1), em_vertex(e, x0, y1, z1);
  em_normal(e, -1, 0, 0);
  em_vertex(e, x0, y0, z0), em_vertex(e, x0, y1, z0), em_vertex(e, x0, y1, z1), em_vertex(e, x0, y0, z1);
  em_normal(e, 1, 0, 0);
  em_vertex(e, x1, y0, z0), em_vertex(e, x1, y0, z1), em_vertex(e, x1, y1, z1), em_vertex(e, x1, y1, z0);
  em_end(e);
}

/* A pier column with rounded ends (semicircles of radius = half its thickness along
 * the line), the usual shape of the piers of Chinese high-speed lines. */
static void column(em_t *e, const block_t *b, const double rgb[3]) {
  enum { SEG = 10 }; /* segments per semicircle */
  double xc = (b->x0 + b->x1) / 2, rad = (b->x1 - b->x0) / 2;
  double yc[2] = {b->y1 - rad, b->y0 + rad};
  double px[2 * SEG + 2], py[2 * SEG + 2], nx[2 * SEG + 2], ny[2 * SEG + 2];
  size_t n = 0;
  for (int end = 0; end < 2; end++)
    for (int k = 0; k <= SEG; k++) {
      double ang = (end == 0 ? 0 : SW_PI) + SW_PI * k / SEG; /* from +x round through +y or -y */
      nx[n] = cos(ang), ny[n] = sin(ang);
      px[n] = xc + rad * nx[n], py[n] = yc[end] + rad * ny[n];
      n++;
    }
  em_color(e, rgb);
  em_begin(e, EM_QUADS);
  for (size_t k = 0; k < n; k++) {
    size_t j = (k + 1) % n;
    em_normal(e, nx[k], ny[k], 0);
    em_vertex(e, px[k], py[k], b->z0), em_vertex(e, px[k], py[k], b->z1);
    em_normal(e, nx[j], ny[j], 0);
    em_vertex(e, px[j], py[j], b->z1), em_vertex(e, px[j], py[j], b->z0);
  }
  em_end(e);
}

/* One rectangle of the section extruded over the span's nodes, each node lowered by
 * its (magnified) deflection; colour per node, normal per face. */
static void girder_rect(em_t *e, const sw_span_model_t *s, const sw_render_rect_t *q, const double *w,
                        const double *t) {
  size_t n = s->n_nodes;
  double X0 = s->line_start_m;
  double c0[3], c1[3];
  em_begin(e, EM_QUADS);
  for (size_t i = 0; i + 1 < n; i++) {
    double xa = X0 + s->x_node[i], xb = X0 + s->x_node[i + 1];
    double da = -w[i], db = -w[i + 1], slope = (db - da) / (xb - xa), nl = sqrt(1 + slope * slope);
    colour_of(t[i], c0), colour_of(t[i + 1], c1);
    /* soffit */
    em_normal(e, slope / nl, 0, -1 / nl);
    em_color(e, c0), em_vertex(e, xa, q->y0, q->z0 + da), em_vertex(e, xa, q->y1, q->z0 + da);
    em_color(e, c1), em_vertex(e, xb, q->y1, q->z0 + db), em_vertex(e, xb, q->y0, q->z0 + db);
    /* top */
    em_normal(e, -slope / nl, 0, 1 / nl);
    em_color(e, c0), em_vertex(e, xa, q->y0, q->z1 + da), em_vertex(e, xa, q->y1, q->z1 + da);
    em_color(e, c1), em_vertex(e, xb, q->y1, q->z1 + db), em_vertex(e, xb, q->y0, q->z1 + db);
    /* sides */
    em_normal(e, 0, -1, 0);
    em_color(e, c0), em_vertex(e, xa, q->y0, q->z0 + da), em_vertex(e, xa, q->y0, q->z1 + da);
    em_color(e, c1), em_vertex(e, xb, q->y0, q->z1 + db), em_vertex(e, xb, q->y0, q->z0 + db);
    em_normal(e, 0, 1, 0);
    em_color(e, c0), em_vertex(e, xa, q->y1, q->z0 + da), em_vertex(e, xa, q->y1, q->z1 + da);
    em_color(e, c1), em_vertex(e, xb, q->y1, q->z1 + db), em_vertex(e, xb, q->y1, q->z0 + db);
  }
  /* end faces */
  for (int end = 0; end < 2; end++) {
    size_t i = end ? n - 1 : 0;
    double x = X0 + s->x_node[i], d = -w[i];
    colour_of(t[i], c0);
    em_normal(e, end ? 1 : -1, 0, 0);
    em_color(e, c0);
    em_vertex(e, x, q->y0, q->z0 + d), em_vertex(e, x, q->y1, q->z0 + d), em_vertex(e, x, q->y1, q->z1 + d),
        em_vertex(e, x, q->y0, q->z1 + d);
  }
  em_end(e);
}

/* Drawn (magnified) deflection at local x, linear between nodes like the surface. */
static double w_at(const sw_span_model_t *s, const double *w, double x) {
  size_t n = s->n_nodes;
  if (x <= s->x_node[0]) return w[0];
  if (x >= s->x_node[n - 1]) return w[n - 1];
  size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (s->x_node[mid] <= x)
      lo = mid;
    else
      hi = mid;
  }
  double u = (x - s->x_node[lo]) / (s->x_node[hi] - s->x_node[lo]);
  return w[lo] + u * (w[hi] - w[lo]);
}

/* A polyline along the girder from x0 to x1 (through the nodes between) at lateral y
 * and height z above the deflected soffit. */
static void along(em_t *e, const sw_span_model_t *s, const double *w, double x0, double x1, double y,
                  double z) {
  double X0 = s->line_start_m;
  em_vertex(e, X0 + x0, y, z - w_at(s, w, x0));
  if (x0 < x1) {
    for (size_t i = 0; i < s->n_nodes; i++)
      if (s->x_node[i] > x0 && s->x_node[i] < x1) em_vertex(e, X0 + s->x_node[i], y, z - w[i]);
  } else {
    for (size_t i = s->n_nodes; i-- > 0;)
      if (s->x_node[i] < x0 && s->x_node[i] > x1) em_vertex(e, X0 + s->x_node[i], y, z - w[i]);
  }
  em_vertex(e, X0 + x1, y, z - w_at(s, w, x1));
}

/* The outline of a zone [x0, x1] on the soffit and on both webs' outer faces. */
static void zone_outline(em_t *e, const sw_span_model_t *s, const sw_render_section_t *sec, const double *w,
                         double x0, double x1) {
  double g = OUTLINE_GAP * sec->depth_m, hb = sec->bottom_w_m / 2, zb = sec->soffit_m - g;
  double zt = sec->web_top_m;
  em_begin(e, EM_LOOP); /* soffit */
  along(e, s, w, x0, x1, -hb, zb);
  along(e, s, w, x1, x0, hb, zb);
  em_end(e);
  for (int side = -1; side <= 1; side += 2) {
    double y = side * (hb + g);
    em_begin(e, EM_LOOP);
    along(e, s, w, x0, x1, y, sec->soffit_m);
    along(e, s, w, x1, x0, y, zt);
    em_end(e);
  }
}

sw_status_t render_scene_gl(sw_ctx_t *ctx, sw_renderer_t *r, const sw_render_scene_t *sc, const double *w,
                            const double *t, const size_t *off) {
  const sw_bridge_model_t *m = sc->model;
  const sw_render_section_t *sec = &r->sec;
  double D = sec->depth_m;
  if (!OSMesaMakeCurrent(r->gl, r->glbuf, GL_UNSIGNED_BYTE, (GLsizei)r->W, (GLsizei)r->H))
    return sw_fail(ctx, SW_EUNAVAILABLE, "render: OSMesa cannot bind its context");
  OSMesaPixelStore(OSMESA_Y_UP, 0);

  /* layout of the page, final pixels */
  sw_render_layout_t *L = &r->lay;
  double fp = r->font_px, W = (double)r->w, H = (double)r->h;
  L->title_h = 3.4 * fp;
  double bar_band = fmax(9.5 * fp, 0.1 * W);
  L->view_x = 0.8 * fp;
  L->view_y = L->title_h + 2.0 * fp; /* room for the span numbers above the deck */
  L->view_w = W - bar_band - L->view_x;
  L->view_h = H - L->view_y - 2.6 * fp; /* legend below */
  L->legend_y = H - 1.5 * fp;
  L->bar_w = 1.2 * fp;
  L->bar_x = W - bar_band + 0.8 * fp;
  L->bar_y = L->title_h + 3.6 * fp;
  L->bar_h = H - L->bar_y - 3.0 * fp;
  if (L->view_w < 8 || L->view_h < 8)
    return sw_fail(ctx, SW_EUSAGE,
                   "render: image %zu × %zu px leaves no room for the bridge beside its labels "
                   "(font %g px)",
                   r->w, r->h, fp);

  block_t blocks[256];
  block_t *bl = blocks;
  if (BLOCKS_MAX(m->n_spans) > sizeof blocks / sizeof blocks[0])
    return sw_fail(ctx, SW_EUSAGE, "render: %zu spans, at most %zu are drawn in one figure", m->n_spans,
                   (sizeof blocks / sizeof blocks[0] - 4) / 2);
  size_t nb = substructure(m, sec, bl);
  camera(r, bl, nb, m, sc->focus_span);

  glViewport(0, 0, (GLsizei)r->W, (GLsizei)r->H);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  double ss = (double)r->ss;
  glViewport((GLint)lround(L->view_x * ss), (GLint)lround((H - L->view_y - L->view_h) * ss),
             (GLsizei)lround(L->view_w * ss), (GLsizei)lround(L->view_h * ss));
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(r->proj);
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(r->view);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_CULL_FACE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  GLfloat amb[4] = {(GLfloat)r->opts.ambient, (GLfloat)r->opts.ambient, (GLfloat)r->opts.ambient, 1};
  GLfloat dif[4] = {(GLfloat)r->opts.diffuse, (GLfloat)r->opts.diffuse, (GLfloat)r->opts.diffuse, 1};
  GLfloat zero[4] = {0, 0, 0, 1};
  /* key light from below the viewer, toward the line's start: the soffit gets 0.76 */
  GLfloat dir[4] = {-0.35f, -0.55f, -0.76f, 0};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glLightfv(GL_LIGHT0, GL_AMBIENT, zero);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
  glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
  glLightfv(GL_LIGHT0, GL_POSITION, dir); /* transformed by the view: a world direction */
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1, 1);

  em_t em = {.r = r};
  r->n_tri = r->n_lin = 0;
  for (size_t i = 0; i < m->n_spans; i++) {
    const sw_span_model_t *s = &m->spans[i];
    for (size_t k = 0; k < sec->n_rect; k++)
      girder_rect(&em, s, &sec->rect[k], w + off[i], t + off[i]);
    /* bearings: one under each web at both ends (they do not deflect) */
    double hb = BEARING_L * D / 2, yb = sec->bottom_w_m / 2 - sec->bottom_w_m / 8;
    for (int e = 0; e < 2; e++) {
      double x = s->line_start_m + (e ? s->span_m : 0);
      for (int side = -1; side <= 1; side += 2)
        box(&em, x - hb, x + hb, side * yb - hb, side * yb + hb, sec->soffit_m - BEARING_H * D, sec->soffit_m,
            GREY_BEARING);
    }
  }
  for (size_t k = 0; k < nb; k++) {
    if (bl[k].kind == 1)
      column(&em, &bl[k], GREY_CONCRETE);
    else
      box(&em, bl[k].x0, bl[k].x1, bl[k].y0, bl[k].y1, bl[k].z0, bl[k].z1, GREY_CONCRETE);
  }
  if (!sc->hide_sensors) {
    double rgb[3], h = SENSOR_L / 2;
    sw_palette_okabe_ito(0, rgb);
    for (size_t j = 0; j < m->n_sensors; j++) {
      const sw_sensor_model_t *sn = &m->sensors[j];
      const sw_span_model_t *s = &m->spans[sn->span - 1];
      double x = s->line_start_m + sn->x_m, d = -w_at(s, w + off[sn->span - 1], sn->x_m);
      double z = sec->soffit_m + d;
      box(&em, x - h, x + h, -h, h, z - SENSOR_H * D, z, rgb);
    }
  }

  /* zone outlines, unlit, drawn over the surfaces they lie on */
  double rgb[3];
  sw_palette_okabe_ito(6, rgb); /* vermillion: far from every viridis colour */
  em_color(&em, rgb);
  for (size_t k = 0; k < m->cfg->damage_count + sc->n_damage; k++) {
    const sw_cfg_damage_t *dz =
        k < m->cfg->damage_count ? &m->cfg->damage[k] : &sc->damage[k - m->cfg->damage_count];
    const sw_span_model_t *s = &m->spans[dz->span - 1];
    double c = sw_span_local_x(s, dz->x_m);
    zone_outline(&em, s, sec, w + off[dz->span - 1], c - dz->length_m / 2, c + dz->length_m / 2);
  }
  if (em.oom) return sw_fail(ctx, SW_ENOMEM, "render: out of memory for the vertex arrays");

  const GLsizei stride = (GLsizei)sizeof(sw_render_vertex_t);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  if (r->n_tri) {
    glVertexPointer(3, GL_FLOAT, stride, r->tri[0].p);
    glNormalPointer(GL_FLOAT, stride, r->tri[0].n);
    glColorPointer(3, GL_FLOAT, stride, r->tri[0].c);
    glDrawArrays(GL_TRIANGLES, 0, (GLsizei)r->n_tri);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisable(GL_LIGHTING);
  glLineWidth((GLfloat)(2.0 * ss));
  if (r->n_lin) {
    glVertexPointer(3, GL_FLOAT, stride, r->lin[0].p);
    glColorPointer(3, GL_FLOAT, stride, r->lin[0].c);
    glDrawArrays(GL_LINES, 0, (GLsizei)r->n_lin);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glFinish();
  GLenum err = glGetError();
  if (err != GL_NO_ERROR) return sw_fail(ctx, SW_ESOFTWARE, "render: OpenGL error 0x%x", (unsigned)err);
  return SW_OK;
}
