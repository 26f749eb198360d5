/* The surfaces of the plot writer (src/plot.h, src/plotparts.h): SVG text
 * through a writer or an RGB raster with the bitmap font, and the
 * primitives drawn on either (text, line, dot, rectangle, polyline). */
#include "plotparts.h"

#include <string.h>

#include "font.h"

#define SVG_CHAR 6.6 /* mean advance of a 12 px sans-serif character [px] */

static void hex(char b[8], isph_colour c) {
  static const char d[] = "0123456789abcdef";
  int k;
  b[0] = '#';
  for (k = 0; k < 6; k++) b[1 + k] = d[(c >> (20 - 4 * k)) & 15u];
  b[7] = '\0';
}

void isph_plot_svg_begin(isph_plot_surface *s, isph_writer *w, int width, int height) {
  s->svg = w;
  s->cv.rgb = NULL;
  s->width = width;
  s->height = height;
  isph_writer_printf(w,
                     "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\" "
                     "font-family=\"sans-serif\" font-size=\"12\">\n"
                     "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                     width, height, width, height);
}

void isph_plot_svg_end(isph_plot_surface *s) { isph_writer_printf(s->svg, "</svg>\n"); }

void isph_plot_raster_begin(isph_plot_surface *s, unsigned char *rgb, int width, int height) {
  s->svg = NULL;
  s->cv.rgb = rgb;
  s->cv.width = width;
  s->cv.height = height;
  s->width = width;
  s->height = height;
  isph_canvas_fill(&s->cv, 0xFFFFFFUL);
}

static int px(double v) { return v >= 0 ? (int)(v + 0.5) : -(int)(-v + 0.5); }

static void escaped(isph_writer *w, const char *t) {
  for (; *t; t++) {
    if (*t == '&') isph_writer_printf(w, "&amp;");
    else if (*t == '<') isph_writer_printf(w, "&lt;");
    else if (*t == '>') isph_writer_printf(w, "&gt;");
    else isph_writer_bytes(w, t, 1);
  }
}

double isph_plot_text_width(const isph_plot_surface *s, const char *text) {
  return s->svg ? SVG_CHAR * (double)strlen(text) : (double)isph_font_width(text, 1);
}

void isph_plot_text(isph_plot_surface *s, double x, double y, int anchor, int up, int bold, isph_colour c,
                    const char *text) {
  if (s->svg) {
    static const char *anchors[3] = {"start", "middle", "end"};
    char col[8];
    hex(col, c);
    if (up)
      isph_writer_printf(s->svg, "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" text-anchor=\"%s\"", x, y,
                         anchors[anchor]);
    else
      isph_writer_printf(s->svg, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"", x, y, anchors[anchor]);
    if (bold) isph_writer_printf(s->svg, " font-weight=\"bold\"");
    if (c != ISPH_PLOT_INK) isph_writer_printf(s->svg, " fill=\"%s\"", col);
    isph_writer_printf(s->svg, ">");
    escaped(s->svg, text);
    isph_writer_printf(s->svg, "</text>\n");
  } else { /* (no bold face in the bitmap font) */
    int w = isph_font_width(text, 1), shift = anchor == 0 ? 0 : anchor == 1 ? w / 2 : w;
    if (up) /* the baseline is the line x; the text reads upward from y (start) */
      isph_font_draw(&s->cv, px(x) - ISPH_FONT_ASCENT, px(y) - w + shift, text, 1, 1, c);
    else
      isph_font_draw(&s->cv, px(x) - shift, px(y) - ISPH_FONT_ASCENT, text, 1, 0, c);
  }
}

static int raster_width(double w) { return w <= 1.2 ? 1 : w <= 2.5 ? 2 : 3; }

void isph_plot_line(isph_plot_surface *s, double x1, double y1, double x2, double y2, isph_colour c, double width,
                    int dashed) {
  if (s->svg) {
    char col[8];
    hex(col, c);
    isph_writer_printf(s->svg,
                       "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%g\"%s/>\n",
                       x1, y1, x2, y2, col, width, dashed ? " stroke-dasharray=\"4 3\"" : "");
  } else {
    isph_canvas_line(&s->cv, px(x1), px(y1), px(x2), px(y2), raster_width(width), dashed ? 4 : 0, NULL, c);
  }
}

void isph_plot_dot(isph_plot_surface *s, double x, double y, double r, isph_colour fill, int ring) {
  if (s->svg) {
    char col[8];
    hex(col, fill);
    isph_writer_printf(s->svg, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%g\" fill=\"%s\" fill-opacity=\"0.8\"%s/>\n", x, y,
                       r, col, ring ? " stroke=\"black\" stroke-width=\"1.5\"" : "");
  } else {
    long cx = (long)(x * ISPH_CANVAS_ONE), cy = (long)(y * ISPH_CANVAS_ONE);
    if (ring) isph_canvas_disc(&s->cv, cx, cy, (long)((r + 1.5) * ISPH_CANVAS_ONE), ISPH_PLOT_INK);
    isph_canvas_disc(&s->cv, cx, cy, (long)(r * ISPH_CANVAS_ONE), fill);
  }
}

void isph_plot_rect(isph_plot_surface *s, double x, double y, double w, double h, isph_colour stroke, int fill_white) {
  if (s->svg) {
    char col[8];
    hex(col, stroke);
    isph_writer_printf(s->svg,
                       "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\" stroke=\"%s\"/>\n", x, y,
                       w, h, fill_white ? "white" : "none", col);
  } else {
    if (fill_white) isph_canvas_rect(&s->cv, px(x), px(y), px(x + w), px(y + h), 0xFFFFFFUL);
    isph_canvas_frame(&s->cv, px(x), px(y), px(x + w), px(y + h), stroke);
  }
}

double isph_plot_line_width(const isph_plot_series *ser) { return ser->width > 0 ? ser->width : 1.5; }

void isph_plot_pen_up(isph_plot_pen *p) {
  if (p->open && p->s->svg) isph_writer_printf(p->s->svg, "\"/>\n");
  p->open = 0;
}

void isph_plot_pen_to(isph_plot_pen *p, double x, double y) {
  if (!p->open) {
    if (p->s->svg) {
      char col[8];
      hex(col, p->ser->colour);
      isph_writer_printf(p->s->svg, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%g\"%s points=\"", col,
                         isph_plot_line_width(p->ser),
                         p->ser->style == ISPH_PLOT_DASHED ? " stroke-dasharray=\"6 4\"" : "");
      isph_writer_printf(p->s->svg, "%.1f,%.1f", x, y);
    }
    p->open = 1;
  } else if (p->s->svg) {
    isph_writer_printf(p->s->svg, " %.1f,%.1f", x, y);
  } else { /* the dash pattern runs on across the segments */
    isph_canvas_line(&p->s->cv, px(p->lx), px(p->ly), px(x), px(y), raster_width(isph_plot_line_width(p->ser)),
                     p->ser->style == ISPH_PLOT_DASHED ? 5 : 0, &p->phase, p->ser->colour);
  }
  p->lx = x;
  p->ly = y;
}
