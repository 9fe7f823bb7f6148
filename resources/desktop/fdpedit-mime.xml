<?xml version="1.0" encoding="UTF-8"?>
<!-- The MPEG-4 facial definition point files fdpedit writes: plain text, one feature point per line. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-mpeg4-fdp">
    <comment>MPEG-4 facial definition points</comment>
    <sub-class-of type="text/plain"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.fdp"/>
  </mime-type>
</mime-info>
