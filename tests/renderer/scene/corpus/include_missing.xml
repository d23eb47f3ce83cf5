<!-- expect: 3: cannot open scene file -->
<scene version="3.0.0">
  <include filename="fragments_that_do_not_exist.xml"/>
</scene>
