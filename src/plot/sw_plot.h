/* strainwatch plot: colour maps and palettes shared by the Cairo charts and the
 * OSMesa render (colour-blind safe: Okabe–Ito for lines, viridis and cividis for maps). */
#ifndef SW_PLOT_H
#define SW_PLOT_H

#include <stddef.h>

typedef enum sw_colormap_id { SW_COLORMAP_VIRIDIS, SW_COLORMAP_CIVIDIS } sw_colormap_id_t;

/* Colour of map m at t in [0, 1] (clamped; NaN gives the map's start) as red, green,
 * blue in [0, 1]: piecewise-linear between the map's published anchor colours
 * (viridis: van der Walt and Smith, matplotlib 2015, CC0; cividis: Nuñez, Anderton and
 * Renslow 2018, PLOS ONE 13(7) e0199239). */
void sw_colormap(sw_colormap_id_t m, double t, double rgb[3]);

/* Okabe and Ito (2008), "Color Universal Design": the eight colours, black first,
 * then orange, sky blue, bluish green, yellow, blue, vermillion, reddish purple. i is
 * taken modulo 8. */
void sw_palette_okabe_ito(size_t i, double rgb[3]);

#endif
