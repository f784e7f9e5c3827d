# The local machine: as many jobs at once as its cores.
cores: all
keep-going: true
rerun-incomplete: true
