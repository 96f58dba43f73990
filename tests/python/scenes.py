"""Small scenes the tests write themselves."""


def quad_at(distance, ortho=False):
    """A 2x2 quad facing the viewer `distance` away along -z, on a blue-grey sky."""
    viewpoint = ("<OrthoViewpoint DEF='Front' position='0 0 0' fieldOfView='-2 -2 2 2'/>" if ortho
                 else "<Viewpoint DEF='Front' position='0 0 0' fieldOfView='0.8'/>")
    return f"""<X3D><Scene>{viewpoint}
<Viewpoint description='Far away' position='0 0 50'/>
<Background skyColor='0.2 0.3 0.4'/>
<Transform DEF='Mover' translation='0 0 -{distance}'><Shape>
<Appearance><Material DEF='Paint' diffuseColor='0.9 0.4 0.1'/></Appearance>
<IndexedFaceSet DEF='Face' coordIndex='0 1 2 3 -1'><Coordinate DEF='Corners' point='-1 -1 0 1 -1 0 1 1 0 -1 1 0'/></IndexedFaceSet>
</Shape></Transform></Scene></X3D>"""


TURNING = """<X3D><Scene>
<Viewpoint position='0 0 6'/>
<Transform DEF='Spin'><Shape><Appearance><Material DEF='Paint' diffuseColor='0.9 0.4 0.1' specularColor='0.8 0.8 0.8'/>
</Appearance><Box/></Shape></Transform>
<TimeSensor DEF='Clock' cycleInterval='4' loop='true'/>
<OrientationInterpolator DEF='Turn' key='0 1' keyValue='0 1 0 0 0 1 0 3.14'/>
<ROUTE fromNode='Clock' fromField='fraction_changed' toNode='Turn' toField='set_fraction'/>
<ROUTE fromNode='Turn' fromField='value_changed' toNode='Spin' toField='set_rotation'/>
</Scene></X3D>"""

SPHERE = """<X3D><Scene><Viewpoint position='0 0 4'/>
<Shape><Appearance><Material diffuseColor='0.2 0.6 0.9' specularColor='1 1 1' shininess='0.3'/></Appearance>
<Sphere/></Shape></Scene></X3D>"""
