<!-- expect: malformed XML: a broken <?xml ...?> declaration -->
<!-- a declaration broken in the middle of the file: the message quotes the text after it and must stay one line (found by the fuzz target) -->
<talus version="1" name="base" dim="2">
  <constants dp="0.1"/>
<?    <polygon material="water" points="0 0 1 0.5"/>
  </geometry>
  <point xml version="1.0"?>
</talus>
