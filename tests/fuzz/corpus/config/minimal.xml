<?xml version="1.0"?>
<yacht><mesh><file>/abs/hull.stl</file></mesh></yacht>
