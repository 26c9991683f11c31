<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
<xacro:macro name="m0"><link name="x"/></xacro:macro>
<xacro:macro name="m1"><xacro:m0/><xacro:m0/></xacro:macro><xacro:macro name="m2"><xacro:m1/><xacro:m1/></xacro:macro>
<xacro:macro name="m3"><xacro:m2/><xacro:m2/></xacro:macro><xacro:macro name="m4"><xacro:m3/><xacro:m3/></xacro:macro>
<xacro:macro name="m5"><xacro:m4/><xacro:m4/></xacro:macro><xacro:macro name="m6"><xacro:m5/><xacro:m5/></xacro:macro>
<xacro:macro name="m7"><xacro:m6/><xacro:m6/></xacro:macro><xacro:macro name="m8"><xacro:m7/><xacro:m7/></xacro:macro>
<xacro:macro name="m9"><xacro:m8/><xacro:m8/></xacro:macro><xacro:macro name="m10"><xacro:m9/><xacro:m9/></xacro:macro>
<xacro:macro name="m11"><xacro:m10/><xacro:m10/></xacro:macro><xacro:macro name="m12"><xacro:m11/><xacro:m11/></xacro:macro>
<xacro:macro name="m13"><xacro:m12/><xacro:m12/></xacro:macro><xacro:macro name="m14"><xacro:m13/><xacro:m13/></xacro:macro>
<xacro:macro name="m15"><xacro:m14/><xacro:m14/></xacro:macro><xacro:macro name="m16"><xacro:m15/><xacro:m15/></xacro:macro>
<xacro:macro name="m17"><xacro:m16/><xacro:m16/></xacro:macro><xacro:macro name="m18"><xacro:m17/><xacro:m17/></xacro:macro>
<xacro:m18/></robot>
