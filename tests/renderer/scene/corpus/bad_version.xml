<!-- expect: 2: unsupported scene version '7.0.0' -->
<scene version="7.0.0">
</scene>
