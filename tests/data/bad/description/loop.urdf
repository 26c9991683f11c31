<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
<joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
<joint name="cb" type="fixed"><parent link="c"/><child link="b"/></joint></robot>
