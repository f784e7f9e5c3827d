# Drawn by topocover; run `gnuplot complexity.gp` to draw it again.
set terminal pngcairo noenhanced size 1200,800 font 'DejaVu Sans,16'
set output 'complexity.png'
set title 'Topological controller on 200 random 50 x 50 worlds'
set xlabel 'landmarks per run (split + merge events)'
set ylabel 'normalised path length L'
set grid
set key top left box opaque
plot 'complexity.dat' index 0 using 1:2 with points pointtype 7 pointsize 0.6 title 'one run', \
     'complexity.dat' index 1 using 1:2 with lines linewidth 2 title 'least squares: L = 1.052 + 0.0000 x  (R² = 0.00)'
set terminal pdfcairo noenhanced size 6in,4in font 'DejaVu Sans,10'
set output 'complexity.pdf'
set title 'Topological controller on 200 random 50 x 50 worlds'
set xlabel 'landmarks per run (split + merge events)'
set ylabel 'normalised path length L'
set grid
set key top left box opaque
plot 'complexity.dat' index 0 using 1:2 with points pointtype 7 pointsize 0.6 title 'one run', \
     'complexity.dat' index 1 using 1:2 with lines linewidth 2 title 'least squares: L = 1.052 + 0.0000 x  (R² = 0.00)'
