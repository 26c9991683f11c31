<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r"><xacro:finger side="left"/></robot>
