<?xml version="1.0"?>
<pointlist><points><point><xworld>12abc</xworld><yworld>0</yworld><ximage>1</ximage><yimage>2</yimage></point><point><xworld>3</xworld><yworld>4</yworld><ximage>5</ximage><yimage>6</yimage></point></points></pointlist>
