<robot name="r"><link name="a"><collision><geometry><mesh filename="no_such_palm.stl"/></geometry></collision></link></robot>
