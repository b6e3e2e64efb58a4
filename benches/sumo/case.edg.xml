<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="E" from="A" to="B" numLanes="9" width="110.8" speed="13.89"/>
</edges>
