# Drawn by topocover; run `gnuplot box_time_to_coverage_90.gp` to draw it again.
set terminal pngcairo noenhanced size 1200,800 font 'DejaVu Sans,16'
set output 'box_time_to_coverage_90.png'
set title 'time_to_coverage.90 by planner'
set xlabel 'planner'
set ylabel 'time_to_coverage.90'
set grid
unset key
set xrange [0.5:3.5]
set style boxplot outliers pointtype 7
set style fill solid 0.3 border
set xtics ('boustrophedon-oracle' 1, 'topological' 3)
plot 'box_time_to_coverage_90.dat' index 0 using (1):2 with boxplot linetype 1 notitle, \
     'box_time_to_coverage_90.dat' index 1 using (3):2 with boxplot linetype 3 notitle
set terminal pdfcairo noenhanced size 6in,4in font 'DejaVu Sans,10'
set output 'box_time_to_coverage_90.pdf'
set title 'time_to_coverage.90 by planner'
set xlabel 'planner'
set ylabel 'time_to_coverage.90'
set grid
unset key
set xrange [0.5:3.5]
set style boxplot outliers pointtype 7
set style fill solid 0.3 border
set xtics ('boustrophedon-oracle' 1, 'topological' 3)
plot 'box_time_to_coverage_90.dat' index 0 using (1):2 with boxplot linetype 1 notitle, \
     'box_time_to_coverage_90.dat' index 1 using (3):2 with boxplot linetype 3 notitle
