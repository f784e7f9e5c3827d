# Drawn by topocover; run `gnuplot landmarks-rate.gp` to draw it again.
set terminal pngcairo noenhanced size 1200,800 font 'DejaVu Sans,16'
set output 'landmarks-rate.png'
set title 'landmark detection against distance beside the strip'
set xlabel 'obstacle''s nearest face from the strip''s line, mm'
set ylabel 'detection rate'
set grid
set key top left box opaque
set yrange [-0.05:1.05]
plot 'landmarks-rate.dat' index 0 using 1:2 with lines linewidth 2 linetype 1 title 'laser', \
     'landmarks-rate.dat' index 1 using 1:2 with lines linewidth 1 dashtype 2 linetype 2 title 'sonar', \
     'landmarks-rate.dat' index 2 using 1:2 with lines linewidth 2 linetype 3 title 'ir', \
     'landmarks-rate.dat' index 3 using 1:2 with lines linewidth 1 dashtype 2 linetype 4 title 'grid'
set terminal pdfcairo noenhanced size 6in,4in font 'DejaVu Sans,10'
set output 'landmarks-rate.pdf'
set title 'landmark detection against distance beside the strip'
set xlabel 'obstacle''s nearest face from the strip''s line, mm'
set ylabel 'detection rate'
set grid
set key top left box opaque
set yrange [-0.05:1.05]
plot 'landmarks-rate.dat' index 0 using 1:2 with lines linewidth 2 linetype 1 title 'laser', \
     'landmarks-rate.dat' index 1 using 1:2 with lines linewidth 1 dashtype 2 linetype 2 title 'sonar', \
     'landmarks-rate.dat' index 2 using 1:2 with lines linewidth 2 linetype 3 title 'ir', \
     'landmarks-rate.dat' index 3 using 1:2 with lines linewidth 1 dashtype 2 linetype 4 title 'grid'
