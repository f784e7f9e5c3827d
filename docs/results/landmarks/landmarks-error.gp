# Drawn by topocover; run `gnuplot landmarks-error.gp` to draw it again.
set terminal pngcairo noenhanced size 1200,800 font 'DejaVu Sans,16'
set output 'landmarks-error.png'
set title 'landmark position error by sensor type'
set xlabel ''
set ylabel '|detected - true|, mm'
set grid
unset key
set xrange [0.5:4.5]
set style boxplot outliers pointtype 7
set style fill solid 0.3 border
set xtics ('laser' 1, 'sonar' 2, 'ir' 3, 'grid' 4)
plot 'landmarks-error.dat' index 0 using (1):2 with boxplot notitle, \
     'landmarks-error.dat' index 1 using (2):2 with boxplot notitle, \
     'landmarks-error.dat' index 2 using (3):2 with boxplot notitle, \
     'landmarks-error.dat' index 3 using (4):2 with boxplot notitle
set terminal pdfcairo noenhanced size 6in,4in font 'DejaVu Sans,10'
set output 'landmarks-error.pdf'
set title 'landmark position error by sensor type'
set xlabel ''
set ylabel '|detected - true|, mm'
set grid
unset key
set xrange [0.5:4.5]
set style boxplot outliers pointtype 7
set style fill solid 0.3 border
set xtics ('laser' 1, 'sonar' 2, 'ir' 3, 'grid' 4)
plot 'landmarks-error.dat' index 0 using (1):2 with boxplot notitle, \
     'landmarks-error.dat' index 1 using (2):2 with boxplot notitle, \
     'landmarks-error.dat' index 2 using (3):2 with boxplot notitle, \
     'landmarks-error.dat' index 3 using (4):2 with boxplot notitle
