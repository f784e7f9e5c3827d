<?xml version="1.0"?>
<!DOCTYPE p [<!ENTITY a "aaaaaaaaaa">]>
<pointlist><points><point><xworld>&a;</xworld><yworld>0</yworld><ximage>1</ximage><yimage>2</yimage></point></points></pointlist>
