<?xml version='1.0'?>
<home version='6500' name='Test.sh3d' wallHeight='250.0'>
  <property name='Author' value='test'/>
  <furnitureVisibleProperty name='NAME'/>
  <room id='room-1' name='Bedroom'>
    <point x='0' y='0'/><point x='400' y='0'/><point x='400' y='300'/><point x='0' y='300'/>
  </room>
  <room id='room-2' name='Kitchen #2'>
    <point x='400' y='0'/><point x='700' y='0'/><point x='700' y='300'/><point x='400' y='300'/>
  </room>
  <room id='room-3'>
    <point x='1000' y='0'/><point x='1200' y='0'/><point x='1200' y='200'/><point x='1000' y='200'/>
  </room>
  <room id='room-4' name='Roof'>
    <point x='2000' y='0'/><point x='2100' y='0'/><point x='2100' y='100'/>
  </room>
  <wall id='wall-1' xStart='-5' yStart='-5' xEnd='705' yEnd='-5' height='250' thickness='10'/>
  <wall id='wall-2' xStart='400' yStart='0' xEnd='400' yEnd='300' height='250' thickness='10'/>
  <pieceOfFurniture id='bed' catalogId='eTeks#bed' name='Double bed' x='200' y='100' width='160' depth='200' height='60' dropOnTopElevation='0.75'/>
  <pieceOfFurniture id='pillow' catalogId='eTeks#pillow' name='Pillow' x='200' y='20' elevation='45' width='50' depth='20' height='10'/>
  <pieceOfFurniture id='table' catalogId='eTeks#bedsideTable' name='Bedside table' x='330' y='25' width='40' depth='40' height='50'/>
  <light id='lamp' catalogId='eTeks#lamp' name='Desk lamp' x='330' y='25' elevation='50' width='15' depth='15' height='40' power='0.5'/>
  <pieceOfFurniture id='picture' catalogId='eTeks#picture' name='Picture' x='100' y='2' elevation='150' width='60' depth='4' height='40'/>
  <pieceOfFurniture id='pendant' catalogId='eTeks#pendant' name='Pendant lamp' x='200' y='200' elevation='200' width='40' depth='40' height='50'/>
  <doorOrWindow id='door' catalogId='eTeks#door' name='Door' x='400' y='150' angle='1.5707964' width='90' depth='10' height='210' dropOnTopElevation='-0.004'/>
  <pieceOfFurniture id='cooker' catalogId='eTeks#cooker' name='Cooker' x='550' y='30' width='60' depth='60' height='85'/>
  <furnitureGroup id='group' name='Group' x='550' y='200' width='120' depth='120' height='90'>
    <pieceOfFurniture id='kt' catalogId='eTeks#table' name='Square table' x='550' y='200' width='80' depth='80' height='74'/>
    <pieceOfFurniture id='c1' catalogId='eTeks#chair' name='Chair' x='500' y='200' angle='4.712389' width='40' depth='40' height='90'/>
    <pieceOfFurniture id='c2' catalogId='eTeks#chair' name='Chair' x='600' y='200' angle='1.5707964' width='40' depth='40' height='90'/>
  </furnitureGroup>
  <pieceOfFurniture id='toilet' catalogId='eTeks#toilet' name='Toilet' x='1100' y='100' width='40' depth='60' height='40'/>
  <pieceOfFurniture id='tree' catalogId='eTeks#tree' name='Tree' x='-500' y='-500' width='300' depth='300' height='600'/>
</home>
