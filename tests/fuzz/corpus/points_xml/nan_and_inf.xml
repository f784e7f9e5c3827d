<?xml version="1.0"?>
<pointlist><points><point><xworld>nan</xworld><yworld>0</yworld><ximage>1</ximage><yimage>2</yimage></point><point><xworld>3</xworld><yworld>inf</yworld><ximage>5</ximage><yimage>6</yimage></point><point><xworld>1e+300</xworld><yworld>1</yworld><ximage>2</ximage><yimage>3</yimage></point></points></pointlist>
