<?xml version="1.0"?>
<!-- kauthpy test fixture (our own): stands in for the bar's Kautham problem. The tampconfig tests only
     need it to exist: Cont and controlfile are resolved relative to its folder first. -->
<Problem name="tiny_bar">
  <Controls robot="controls/bar_base.cntr"/>
</Problem>
