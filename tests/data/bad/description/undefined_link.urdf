<robot name="r"><link name="palm"/><joint name="j" type="fixed"><parent link="palm"/><child link="finger"/></joint></robot>
