<?xml version="1.0"?>
<opencv_storage><a>1</a></opencv_storage>
