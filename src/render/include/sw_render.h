/* strainwatch render: the deformed 3-D box-girder bridge (girders extruded from the
 * configuration's layered section, bearings, piers, abutments) drawn off-screen with
 * OSMesa (llvmpipe, fixed-function GL), coloured by bottom-fibre strain through
 * viridis, degradation zones outlined and sensors marked; title, magnification,
 * span numbers and the colour bar composited with Cairo and Pango; PNG output.
 *
 * Coordinates of a span (sw_model.h): x along the span from its start bearing, y
 * lateral from the girder's centre line (positive away from the viewer), z up from
 * the soffit of the undeformed girder. Deflection w is positive downward.
 *
 * Same input, same bytes out: llvmpipe rasterises deterministically, text is drawn
 * without hinting, the PNG carries no time stamp. */
#ifndef SW_RENDER_H
#define SW_RENDER_H

#include <stdbool.h>
#include <stddef.h>

#include "sw_config.h"
#include "sw_core.h"
#include "sw_model.h"

/* Most llvmpipe rasteriser threads sw_render_setup_env accepts (Mesa 22's
 * LP_MAX_THREADS is 32). */
#define SW_RENDER_THREADS_MAX 32

/* Process-global set-up of the OSMesa driver: call from main (cli/, tests, benches)
 * before the first renderer, never from library code. Sets GALLIUM_DRIVER=llvmpipe
 * (an unknown driver name crashes Mesa) and LP_NUM_THREADS=threads (0: rasterise in
 * the calling thread; 1..SW_RENDER_THREADS_MAX worker threads). Mesa reads both once,
 * when the process creates its first OSMesa context; later calls change nothing for
 * the running process. SW_EUSAGE for a thread count out of range, SW_ESOFTWARE if
 * the environment cannot be set. */
sw_status_t sw_render_setup_env(sw_ctx_t *ctx, int threads);

/* Options of a renderer; sw_render_opts_default fills the documented defaults. */
typedef struct sw_render_opts {
  unsigned supersample; /* anti-aliasing: the scene is drawn at this many times the
                           size and box-filtered down, 1..4; default 3 */
  double azimuth_deg;   /* camera direction from the bridge's normal, turned toward
                           the start of the line; default 32 */
  double elevation_deg; /* camera height angle; negative looks up at the soffit (the
                           bottom flange carries the sensors); default -26 */
  double fov_deg;       /* vertical field of view, sets the perspective; default 24 */
  double ambient;       /* ambient light, 0..1; default 0.40 */
  double diffuse;       /* directional (key) light, 0..1; default 0.80. The key light
                           comes from below the viewer so the soffit is lit at 0.76 of
                           full: ambient + 0.76·diffuse = 1 shows it in the colour
                           bar's own colours */
  const char *font;     /* Pango family; default "DejaVu Sans" (borrowed) */
  double font_px;       /* label size in pixels; 0 (default): image height / 48, at
                           least 10 */
} sw_render_opts_t;

void sw_render_opts_default(sw_render_opts_t *o);

/* An off-screen renderer: one OSMesa context and the pixel buffers of one image
 * size, created once and reused for any number of figures. */
typedef struct sw_renderer sw_renderer_t;

/* Creates a renderer of w_px × h_px (final image) with opts (NULL: defaults).
 * SW_EUSAGE for a zero size, a size whose supersampled buffer exceeds OSMesa's limit
 * or options out of range; SW_EUNAVAILABLE, with the reason, if GALLIUM_DRIVER names
 * a driver other than llvmpipe or softpipe (Mesa would crash on it) or OSMesa cannot
 * create or bind its context. Caller destroys with sw_renderer_destroy. */
sw_status_t sw_renderer_create(sw_ctx_t *ctx, size_t w_px, size_t h_px, const sw_render_opts_t *opts,
                               sw_renderer_t **out);
/* Frees a renderer; accepts NULL and half-built renderers. */
void sw_renderer_destroy(sw_renderer_t *r);

/* What to draw on one span. Deflection: from u (the span's free-DOF vector, n_dof
 * values, evaluated with sw_span_deflection at the nodes) or else from w_node_m (one
 * value per node, m, positive down); both NULL: undeformed. strain_ue: bottom-fibre
 * strain at each node (n_nodes values, µε, tension positive); NULL: not coloured.
 * All arrays are borrowed for the call. */
typedef struct sw_render_span {
  const double *u;
  const double *w_node_m;
  const double *strain_ue;
} sw_render_span_t;

/* A figure. Fields left zero or NULL take the behaviour in brackets. */
typedef struct sw_render_scene {
  const sw_bridge_model_t *model; /* required; borrowed */
  const sw_render_span_t *spans;  /* model->n_spans entries [all undeformed, grey] */
  double magnification;           /* deflection scale of the drawing; 0: chosen so the
                                     largest deflection draws as 1/20 of the girder
                                     depth, rounded to 1, 2 or 5 × 10^k */
  bool strain_range_given;        /* colour bar from strain_min_ue to strain_max_ue
                                     [from the smallest to the largest strain given;
                                     a constant strain gets a 1 µε range around it];
                                     strains outside draw in the end colours */
  double strain_min_ue, strain_max_ue;
  const sw_cfg_damage_t *damage; /* zones outlined besides model->cfg->damage (e.g.
                                    the extra zones the model was built with) */
  size_t n_damage;
  unsigned focus_span; /* 1-based span the camera frames, its neighbours cut
                          by the frame [0: the whole bridge] */
  bool hide_sensors;   /* [sensors of the model drawn as markers] */
  const char *bridge;  /* title: bridge name [model->name] */
  const char *span;    /* title: "span …" part, e.g. "2" [omitted] */
  const char *period;  /* title: "period …" part, e.g. "2026-11" [omitted] */
  const char *note;    /* appended to the second line [nothing] */
  const sw_tr_t *tr;   /* the language of the words drawn [NULL: English] */
} sw_render_scene_t;

/* Draws a figure into the renderer's image (replacing the previous one). SW_EUSAGE
 * for a scene without a model, a magnification < 0, an empty/inverted given strain
 * range, a focus or zone span the bridge does not have, or an image too small for its
 * labels; SW_EDATA, naming span and node, for a non-finite deflection or strain;
 * SW_ECONFIG for a section without plates; SW_EUNAVAILABLE if OSMesa cannot bind the
 * context; SW_ENOMEM. After a failure no figure is drawn (info->drawn is false). */
sw_status_t sw_renderer_draw(sw_ctx_t *ctx, sw_renderer_t *r, const sw_render_scene_t *scene);

#define SW_RENDER_TICKS_MAX 16

/* What the last draw put on the image, for reports and tests. */
typedef struct sw_render_info {
  bool drawn;                          /* a figure has been drawn */
  double magnification;                /* used (given or automatic) */
  double peak_deflection_m;            /* largest |w| of the scene */
  char magnification_label[64];        /* as printed, e.g. "deflection × 2000" */
  bool has_colorbar;                   /* some span had strains */
  double strain_min_ue, strain_max_ue; /* colour bar range */
  size_t n_ticks;                      /* colour bar labels, bottom (min) first, top (max) last */
  double tick_ue[SW_RENDER_TICKS_MAX];
  char tick_label[SW_RENDER_TICKS_MAX][32];
  double colorbar_px[4]; /* the bar's x, y (top), width, height in image pixels */
  char title[512];       /* first line as printed */
  char gl_renderer[128]; /* GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" */
} sw_render_info_t;

/* The renderer's record of the last draw; never NULL. */
const sw_render_info_t *sw_renderer_info(const sw_renderer_t *r);

/* Projects a point of span s (its local x, y, z; no deflection applied — subtract
 * w·magnification from z for a deflected point) with the camera of the last draw
 * into image pixels: px to the right and py down from the top-left corner, in pixel
 * units (the centre of pixel (i, j) is (i + 0.5, j + 0.5)). SW_EUSAGE before the
 * first draw or for a point behind the camera. */
sw_status_t sw_renderer_project(const sw_renderer_t *r, const sw_span_model_t *s, double x_m, double y_m,
                                double z_m, double *px, double *py);

/* The image of the last draw in Cairo's CAIRO_FORMAT_ARGB32 (native-endian 32-bit
 * pixels 0xAARRGGBB, alpha 255), w × h pixels, rows stride bytes apart; owned by the
 * renderer, valid until the next draw or destroy. A report wraps it with
 * cairo_image_surface_create_for_data to place it on a page. */
const unsigned char *sw_renderer_pixels(const sw_renderer_t *r, size_t *w, size_t *h, size_t *stride);
/* Copies the image as 8-bit R, G, B, A bytes, w·h·4 of them, rows top first. */
void sw_renderer_copy_rgba(const sw_renderer_t *r, unsigned char *rgba);

/* Writes the image of the last draw as an 8-bit RGB PNG at path, atomically (a
 * temporary file in the same folder, then rename). SW_EUSAGE before the first draw,
 * SW_ECANTCREAT naming the path if it cannot be created, SW_EIO on a write error. */
sw_status_t sw_render_write_png(sw_ctx_t *ctx, const sw_renderer_t *r, const char *path);

#endif
