<!-- expect: 2: lacks the version attribute -->
<scene>
</scene>
