/* Internals of the render module shared by its files: the renderer object, the box
 * section outline, the page layout and the camera. */
#ifndef SW_RENDER_PRIVATE_H
#define SW_RENDER_PRIVATE_H

#include <GL/osmesa.h>
#include <cairo.h>
#include <pango/pangocairo.h>

#include "sw_render.h"

/* The section as rectangles in (y, z): top slab, the two webs, bottom slab (or
 * whatever plates the configuration has), each extruded along the girder. */
#define SW_RENDER_RECTS_MAX 16
typedef struct sw_render_rect {
  double y0, y1, z0, z1;
} sw_render_rect_t;

typedef struct sw_render_section {
  sw_render_rect_t rect[SW_RENDER_RECTS_MAX];
  size_t n_rect;
  double depth_m;    /* soffit to the top of the highest plate */
  double soffit_m;   /* lowest plate bottom (0 for a valid configuration) */
  double bottom_w_m; /* width of the bottom slab: the soffit the zones are drawn on */
  double web_top_m;  /* top of the webs' outer faces (underside of the top slab) */
  double top_w_m;    /* widest plate */
} sw_render_section_t;

/* Page areas in final pixels, y down from the top. */
typedef struct sw_render_layout {
  double title_h;                        /* band of the two title lines */
  double view_x, view_y, view_w, view_h; /* the 3-D picture */
  double bar_x, bar_y, bar_w, bar_h;     /* the colour bar itself */
  double legend_y;                       /* baseline band of the legend */
} sw_render_layout_t;

/* A vertex of the arrays handed to glDrawArrays. */
typedef struct sw_render_vertex {
  GLfloat p[3], n[3], c[3];
} sw_render_vertex_t;

struct sw_renderer {
  size_t w, h; /* final image */
  size_t ss;   /* supersampling factor */
  size_t W, H; /* GL buffer: w·ss × h·ss */
  sw_render_opts_t opts;
  char font[128];
  double font_px;

  OSMesaContext gl;
  unsigned char *glbuf; /* W × H × RGBA, rows top first (OSMESA_Y_UP off) */
  unsigned char *img;   /* w × h ARGB32 (cairo), the image handed out */
  size_t stride;
  unsigned char *rgb; /* w × h × 3 for the PNG encoder */
  cairo_surface_t *surf;
  PangoFontMap *fontmap;
  PangoContext *pctx;
  PangoLayout *layout;

  double *work; /* per-node deflection and colour parameter, grown as needed */
  size_t work_n;
  size_t *offs; /* first node of each span in work */
  size_t offs_n;
  sw_render_vertex_t *tri, *lin; /* lit triangles and unlit line segments, grown as needed */
  size_t n_tri, cap_tri, n_lin, cap_lin;

  double view[16], proj[16]; /* camera of the last draw, column-major as GL */
  sw_render_layout_t lay;
  sw_render_section_t sec;
  sw_render_info_t info;
};

/* Builds the section outline from the configuration's plates. SW_ECONFIG without plates. */
sw_status_t render_section_build(sw_ctx_t *ctx, const sw_cfg_section_t *cfg, sw_render_section_t *sec);

/* Draws the GL part of the scene into r->glbuf and sets the camera. w and t are the
 * per-span deflections (m) and colour parameters (NaN: no strain) at the nodes,
 * span i's at offsets[i]. */
sw_status_t render_scene_gl(sw_ctx_t *ctx, sw_renderer_t *r, const sw_render_scene_t *scene, const double *w,
                            const double *t, const size_t *offsets);

/* Composites the labels, the colour bar and the legend onto r->img. */
void render_overlay(sw_renderer_t *r, const sw_render_scene_t *scene, bool any_zone, bool any_sensor);

/* Colour bar ticks of [lo, hi] into info (ends always labelled). */
void render_ticks(double lo, double hi, sw_render_info_t *info);

/* Projects a world point (line coordinate X, lateral Y, height Z) with the camera of
 * the last draw; false behind the camera. */
bool render_project_world(const sw_renderer_t *r, double X, double Y, double Z, double *px, double *py);

#endif
