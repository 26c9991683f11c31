<robot name="r"><link name="a"><collision><geometry><mesh filename="package://vendor_description/palm.stl"/></geometry></collision></link></robot>
