xworld,yworld,ximage,yimage
0,0,1,2
