<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
<xacro:macro name="again" params="n"><link name="l${n}"/><xacro:again n="${n + 1}"/></xacro:macro><xacro:again n="0"/></robot>
