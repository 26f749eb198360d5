/* A small bitmap font for labels in pictures (frames, plots): printable
 * ASCII, 5 pixels wide at most (proportional), 7 rows above the baseline and
 * 2 below, drawn at an integer scale, upright or turned a quarter turn
 * anticlockwise (read from bottom to top, for the label of a vertical axis).
 * The glyphs are drawn for this project; characters outside 32..126 show as
 * '?'. */
#ifndef ISPH_FONT_H
#define ISPH_FONT_H

#include "canvas.h"

#define ISPH_FONT_ROWS 9   /* rows of a glyph: 7 above the baseline, 2 below */
#define ISPH_FONT_ASCENT 7 /* rows above the baseline (capitals and digits) */
#define ISPH_FONT_GAP 1    /* columns between glyphs */

/* Width of one glyph (1..5 columns) and its rows: bit 4 is the leftmost column. */
int isph_font_glyph(char ch, unsigned char rows[ISPH_FONT_ROWS]);
/* Width in pixels of the text at the scale (no gap after the last glyph). */
int isph_font_width(const char *text, int scale);
/* Height in pixels of a line of text at the scale (ISPH_FONT_ROWS * scale). */
int isph_font_height(int scale);
/* Draw text with the top-left corner of its box at (x, y). up = 1 turns it
 * a quarter turn anticlockwise: the box is then isph_font_height wide and
 * isph_font_width high, (x, y) still its top-left corner. */
void isph_font_draw(const isph_canvas *cv, int x, int y, const char *text, int scale, int up, isph_colour c);

#endif
