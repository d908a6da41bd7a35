/* Colour maps (viridis, cividis) and the Okabe–Ito line palette. */
#include <math.h>

#include "sw_plot.h"

/* Anchors at t = 0, 1/16, ..., 1, within a few units in 255 of the published
 * 256-entry tables (exact at the ends); linear between them. */
#define SW_MAP_ANCHORS 17
static const unsigned char viridis[SW_MAP_ANCHORS][3] = {
    {68, 1, 84},    {72, 26, 108},  {71, 47, 125},  {65, 68, 135},  {59, 82, 139},  {51, 99, 141},
    {44, 114, 142}, {38, 130, 142}, {33, 145, 140}, {31, 160, 136}, {40, 174, 128}, {63, 188, 115},
    {94, 201, 98},  {132, 212, 75}, {173, 220, 48}, {216, 226, 25}, {253, 231, 37}};
static const unsigned char cividis[SW_MAP_ANCHORS][3] = {
    {0, 34, 78},     {0, 42, 102},    {27, 52, 108},   {53, 63, 108},   {72, 75, 109},   {88, 87, 112},
    {103, 100, 115}, {117, 112, 117}, {124, 123, 120}, {145, 137, 118}, {161, 150, 117}, {177, 163, 114},
    {195, 177, 108}, {212, 192, 100}, {230, 206, 89},  {245, 221, 75},  {254, 232, 56}};

void sw_colormap(sw_colormap_id_t m, double t, double rgb[3]) {
  const unsigned char(*tab)[3] = m == SW_COLORMAP_CIVIDIS ? cividis : viridis;
  if (!(t > 0)) t = 0; /* also NaN */
  if (t > 1) t = 1;
  double s = t * (SW_MAP_ANCHORS - 1);
  int i = (int)floor(s);
  if (i >= SW_MAP_ANCHORS - 1) i = SW_MAP_ANCHORS - 2;
  double w = s - i;
  for (int k = 0; k < 3; k++)
    rgb[k] = ((1 - w) * tab[i][k] + w * tab[i + 1][k]) / 255.0;
}

void sw_palette_okabe_ito(size_t i, double rgb[3]) {
  static const unsigned char pal[8][3] = {{0, 0, 0},      {230, 159, 0}, {86, 180, 233}, {0, 158, 115},
                                          {240, 228, 66}, {0, 114, 178}, {213, 94, 0},   {204, 121, 167}};
  for (int k = 0; k < 3; k++)
    rgb[k] = pal[i % 8][k] / 255.0;
}
