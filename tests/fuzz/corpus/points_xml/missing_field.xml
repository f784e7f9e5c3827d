<?xml version="1.0"?>
<pointlist><points><point><xworld>0</xworld><yworld>0</yworld><ximage>1</ximage><yimage>2</yimage></point><point><xworld>1</xworld><ximage>3</ximage><yimage>4</yimage></point></points></pointlist>
