# Drawn by topocover; run `gnuplot coverage_curves.gp` to draw it again.
set terminal pngcairo noenhanced size 1200,800 font 'DejaVu Sans,16'
set output 'coverage_curves.png'
set title 'Coverage over time by planner: median of the runs (solid), quartiles (dashed)'
set xlabel 't (motion commands on the grid, seconds on the floor)'
set ylabel 'coverage C'
set grid
set key top left box opaque
set yrange [0:1.02]
plot 'coverage_curves.dat' index 0 using 1:2 with lines linewidth 2 linetype 1 title 'boustrophedon-oracle (14 runs)', \
     'coverage_curves.dat' index 1 using 1:2 with lines linewidth 1 dashtype 2 linetype 1 notitle, \
     'coverage_curves.dat' index 2 using 1:2 with lines linewidth 1 dashtype 2 linetype 1 notitle, \
     'coverage_curves.dat' index 3 using 1:2 with lines linewidth 2 linetype 2 title 'random-bounce (14 runs)', \
     'coverage_curves.dat' index 4 using 1:2 with lines linewidth 1 dashtype 2 linetype 2 notitle, \
     'coverage_curves.dat' index 5 using 1:2 with lines linewidth 1 dashtype 2 linetype 2 notitle, \
     'coverage_curves.dat' index 6 using 1:2 with lines linewidth 2 linetype 3 title 'topological (14 runs)', \
     'coverage_curves.dat' index 7 using 1:2 with lines linewidth 1 dashtype 2 linetype 3 notitle, \
     'coverage_curves.dat' index 8 using 1:2 with lines linewidth 1 dashtype 2 linetype 3 notitle
set terminal pdfcairo noenhanced size 6in,4in font 'DejaVu Sans,10'
set output 'coverage_curves.pdf'
set title 'Coverage over time by planner: median of the runs (solid), quartiles (dashed)'
set xlabel 't (motion commands on the grid, seconds on the floor)'
set ylabel 'coverage C'
set grid
set key top left box opaque
set yrange [0:1.02]
plot 'coverage_curves.dat' index 0 using 1:2 with lines linewidth 2 linetype 1 title 'boustrophedon-oracle (14 runs)', \
     'coverage_curves.dat' index 1 using 1:2 with lines linewidth 1 dashtype 2 linetype 1 notitle, \
     'coverage_curves.dat' index 2 using 1:2 with lines linewidth 1 dashtype 2 linetype 1 notitle, \
     'coverage_curves.dat' index 3 using 1:2 with lines linewidth 2 linetype 2 title 'random-bounce (14 runs)', \
     'coverage_curves.dat' index 4 using 1:2 with lines linewidth 1 dashtype 2 linetype 2 notitle, \
     'coverage_curves.dat' index 5 using 1:2 with lines linewidth 1 dashtype 2 linetype 2 notitle, \
     'coverage_curves.dat' index 6 using 1:2 with lines linewidth 2 linetype 3 title 'topological (14 runs)', \
     'coverage_curves.dat' index 7 using 1:2 with lines linewidth 1 dashtype 2 linetype 3 notitle, \
     'coverage_curves.dat' index 8 using 1:2 with lines linewidth 1 dashtype 2 linetype 3 notitle
