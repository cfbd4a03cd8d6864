# tests/pictures/fig_common.gp — what the three figure scripts share: the
# PNG terminal (pngcairo, size w x h from the caller), the panel layout
# ((a) over (b) when a comparison log is given, as in the paper's Fig. 3
# and 4), panel titles and the colours.
# Caller variables: out, w, h, title, db ("" for one panel), la, lb.
set terminal pngcairo size w, h enhanced font "DejaVu Sans,10" linewidth 1
set output out
set datafile missing "NaN"
set grid lc rgb "#d0d0d0"
set key outside right top vertical noenhanced
# Fixed margins, so that panels (a) and (b) share their x axis exactly.
set lmargin at screen 0.07
set rmargin at screen 0.78
panels = (db eq "") ? 1 : 2
if (panels == 2) {
  set multiplot layout 2, 1 title title noenhanced
}
# A panel's title: its label; with one panel the figure title before it.
join(a, b) = (a eq "") ? b : ((b eq "") ? a : a . " - " . b)
panel_title(p) = (panels == 1) ? join(title, la) : ((p == 1) ? la : lb)
# Twelve distinct colours (fig. 4 uses six: right leg solid, left dashed).
array colour[12] = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", \
                    "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#393b79", "#ad494a"]
