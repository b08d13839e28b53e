(define (problem sokomindplus_problem)
  (:domain sokomindplus)
  (:objects
        r - robot
        b0 - obj
        b1 - obj
        b2 - obj
        b3 - obj
        b4 - obj
        b5 - obj
        b6 - obj
        b7 - obj
        b8 - obj
        b9 - obj
        b10 - obj
        b11 - obj
        b12 - obj
        b13 - obj
        b14 - obj
        b15 - obj
        p0 - pos
        p1 - pos
        p2 - pos
        p3 - pos
        p4 - pos
        p5 - pos
        p6 - pos
        p7 - pos
        p8 - pos
        p9 - pos
        p10 - pos
        p11 - pos
        p12 - pos
        p13 - pos
        p14 - pos
        p15 - pos
        p16 - pos
        p17 - pos
        p18 - pos
        p19 - pos
        p20 - pos
        p21 - pos
        p22 - pos
        p23 - pos
        p24 - pos
        p25 - pos
        p26 - pos
        p27 - pos
        p28 - pos
        p29 - pos
        p30 - pos
        p31 - pos
        p32 - pos
        p33 - pos
        p34 - pos
        p35 - pos
        p36 - pos
        p37 - pos
        p38 - pos
        p39 - pos
        p40 - pos
        p41 - pos
        p42 - pos
        p43 - pos
        p44 - pos
        p45 - pos
        p46 - pos
        p47 - pos
        p48 - pos
        p49 - pos
        p50 - pos
        p51 - pos
        p52 - pos
        p53 - pos
        p54 - pos
        p55 - pos
        p56 - pos
        p57 - pos
        p58 - pos
        p59 - pos
        p60 - pos
        p61 - pos
        p62 - pos
        p63 - pos
        p64 - pos
        p65 - pos
        p66 - pos
        p67 - pos
        p68 - pos
        p69 - pos
        p70 - pos
        p71 - pos
        p72 - pos
        p73 - pos
        p74 - pos
        p75 - pos
        p76 - pos
        p77 - pos
        p78 - pos
        p79 - pos
        p80 - pos
        p81 - pos
        p82 - pos
        p83 - pos
        p84 - pos
        p85 - pos
        p86 - pos
        p87 - pos
        p88 - pos
        p89 - pos
        p90 - pos
        p91 - pos
        p92 - pos
        p93 - pos
        p94 - pos
        p95 - pos
        p96 - pos
        p97 - pos
        p98 - pos
        p99 - pos
  )
  (:init
        (rAt r p61)
        (oAt b0 p32)
        (isBox b0)
        (oAt b1 p27)
        (isBox b1)
        (oAt b2 p99)
        (isBox b2)
        (oAt b3 p2)
        (isBox b3)
        (oAt b4 p4)
        (isBox b4)
        (oAt b5 p67)
        (isBox b5)
        (oAt b6 p79)
        (isBox b6)
        (oAt b7 p44)
        (isBox b7)
        (oAt b8 p28)
        (isBox b8)
        (oAt b9 p51)
        (isBox b9)
        (oAt b10 p10)
        (isBox b10)
        (oAt b11 p56)
        (isBox b11)
        (oAt b12 p65)
        (isBox b12)
        (oAt b13 p5)
        (isBox b13)
        (oAt b14 p82)
        (isBox b14)
        (oAt b15 p58)
        (isBox b15)
        (posEmpty p0)
        (posEmpty p3)
        (posEmpty p6)
        (posEmpty p9)
        (posEmpty p12)
        (posEmpty p13)
        (posEmpty p16)
        (posEmpty p20)
        (posEmpty p23)
        (posEmpty p24)
        (posEmpty p26)
        (posEmpty p29)
        (posEmpty p30)
        (posEmpty p33)
        (posEmpty p34)
        (posEmpty p35)
        (posEmpty p36)
        (posEmpty p37)
        (posEmpty p38)
        (posEmpty p39)
        (posEmpty p40)
        (posEmpty p41)
        (posEmpty p46)
        (posEmpty p47)
        (posEmpty p48)
        (posEmpty p49)
        (posEmpty p50)
        (posEmpty p52)
        (posEmpty p53)
        (posEmpty p54)
        (posEmpty p55)
        (posEmpty p61)
        (posEmpty p63)
        (posEmpty p66)
        (posEmpty p68)
        (posEmpty p69)
        (posEmpty p70)
        (posEmpty p71)
        (posEmpty p72)
        (posEmpty p73)
        (posEmpty p75)
        (posEmpty p76)
        (posEmpty p77)
        (posEmpty p78)
        (posEmpty p80)
        (posEmpty p83)
        (posEmpty p85)
        (posEmpty p86)
        (posEmpty p87)
        (posEmpty p90)
        (posEmpty p93)
        (posEmpty p94)
        (posEmpty p95)
        (posEmpty p96)
        (posEmpty p97)
        (posEmpty p98)
        (downTo p10 p0)
        (upTo p0 p10)
        (downTo p12 p2)
        (upTo p2 p12)
        (rightTo p3 p2)
        (leftTo p2 p3)
        (downTo p13 p3)
        (upTo p3 p13)
        (leftTo p2 p3)
        (rightTo p3 p2)
        (rightTo p4 p3)
        (leftTo p3 p4)
        (leftTo p3 p4)
        (rightTo p4 p3)
        (rightTo p5 p4)
        (leftTo p4 p5)
        (leftTo p4 p5)
        (rightTo p5 p4)
        (rightTo p6 p5)
        (leftTo p5 p6)
        (downTo p16 p6)
        (upTo p6 p16)
        (leftTo p5 p6)
        (rightTo p6 p5)
        (upTo p0 p10)
        (downTo p10 p0)
        (downTo p20 p10)
        (upTo p10 p20)
        (upTo p2 p12)
        (downTo p12 p2)
        (rightTo p13 p12)
        (leftTo p12 p13)
        (upTo p3 p13)
        (downTo p13 p3)
        (downTo p23 p13)
        (upTo p13 p23)
        (leftTo p12 p13)
        (rightTo p13 p12)
        (upTo p6 p16)
        (downTo p16 p6)
        (downTo p26 p16)
        (upTo p16 p26)
        (upTo p10 p20)
        (downTo p20 p10)
        (downTo p30 p20)
        (upTo p20 p30)
        (upTo p13 p23)
        (downTo p23 p13)
        (downTo p33 p23)
        (upTo p23 p33)
        (rightTo p24 p23)
        (leftTo p23 p24)
        (downTo p34 p24)
        (upTo p24 p34)
        (leftTo p23 p24)
        (rightTo p24 p23)
        (upTo p16 p26)
        (downTo p26 p16)
        (downTo p36 p26)
        (upTo p26 p36)
        (rightTo p27 p26)
        (leftTo p26 p27)
        (downTo p37 p27)
        (upTo p27 p37)
        (leftTo p26 p27)
        (rightTo p27 p26)
        (rightTo p28 p27)
        (leftTo p27 p28)
        (downTo p38 p28)
        (upTo p28 p38)
        (leftTo p27 p28)
        (rightTo p28 p27)
        (rightTo p29 p28)
        (leftTo p28 p29)
        (downTo p39 p29)
        (upTo p29 p39)
        (leftTo p28 p29)
        (rightTo p29 p28)
        (upTo p20 p30)
        (downTo p30 p20)
        (downTo p40 p30)
        (upTo p30 p40)
        (rightTo p33 p32)
        (leftTo p32 p33)
        (upTo p23 p33)
        (downTo p33 p23)
        (leftTo p32 p33)
        (rightTo p33 p32)
        (rightTo p34 p33)
        (leftTo p33 p34)
        (upTo p24 p34)
        (downTo p34 p24)
        (downTo p44 p34)
        (upTo p34 p44)
        (leftTo p33 p34)
        (rightTo p34 p33)
        (rightTo p35 p34)
        (leftTo p34 p35)
        (leftTo p34 p35)
        (rightTo p35 p34)
        (rightTo p36 p35)
        (leftTo p35 p36)
        (upTo p26 p36)
        (downTo p36 p26)
        (downTo p46 p36)
        (upTo p36 p46)
        (leftTo p35 p36)
        (rightTo p36 p35)
        (rightTo p37 p36)
        (leftTo p36 p37)
        (upTo p27 p37)
        (downTo p37 p27)
        (downTo p47 p37)
        (upTo p37 p47)
        (leftTo p36 p37)
        (rightTo p37 p36)
        (rightTo p38 p37)
        (leftTo p37 p38)
        (upTo p28 p38)
        (downTo p38 p28)
        (downTo p48 p38)
        (upTo p38 p48)
        (leftTo p37 p38)
        (rightTo p38 p37)
        (rightTo p39 p38)
        (leftTo p38 p39)
        (upTo p29 p39)
        (downTo p39 p29)
        (downTo p49 p39)
        (upTo p39 p49)
        (leftTo p38 p39)
        (rightTo p39 p38)
        (upTo p30 p40)
        (downTo p40 p30)
        (downTo p50 p40)
        (upTo p40 p50)
        (rightTo p41 p40)
        (leftTo p40 p41)
        (downTo p51 p41)
        (upTo p41 p51)
        (leftTo p40 p41)
        (rightTo p41 p40)
        (upTo p34 p44)
        (downTo p44 p34)
        (downTo p54 p44)
        (upTo p44 p54)
        (upTo p36 p46)
        (downTo p46 p36)
        (downTo p56 p46)
        (upTo p46 p56)
        (rightTo p47 p46)
        (leftTo p46 p47)
        (upTo p37 p47)
        (downTo p47 p37)
        (leftTo p46 p47)
        (rightTo p47 p46)
        (rightTo p48 p47)
        (leftTo p47 p48)
        (upTo p38 p48)
        (downTo p48 p38)
        (downTo p58 p48)
        (upTo p48 p58)
        (leftTo p47 p48)
        (rightTo p48 p47)
        (rightTo p49 p48)
        (leftTo p48 p49)
        (upTo p39 p49)
        (downTo p49 p39)
        (leftTo p48 p49)
        (rightTo p49 p48)
        (upTo p40 p50)
        (downTo p50 p40)
        (rightTo p51 p50)
        (leftTo p50 p51)
        (upTo p41 p51)
        (downTo p51 p41)
        (downTo p61 p51)
        (upTo p51 p61)
        (leftTo p50 p51)
        (rightTo p51 p50)
        (rightTo p52 p51)
        (leftTo p51 p52)
        (leftTo p51 p52)
        (rightTo p52 p51)
        (rightTo p53 p52)
        (leftTo p52 p53)
        (downTo p63 p53)
        (upTo p53 p63)
        (leftTo p52 p53)
        (rightTo p53 p52)
        (rightTo p54 p53)
        (leftTo p53 p54)
        (upTo p44 p54)
        (downTo p54 p44)
        (leftTo p53 p54)
        (rightTo p54 p53)
        (rightTo p55 p54)
        (leftTo p54 p55)
        (downTo p65 p55)
        (upTo p55 p65)
        (leftTo p54 p55)
        (rightTo p55 p54)
        (rightTo p56 p55)
        (leftTo p55 p56)
        (upTo p46 p56)
        (downTo p56 p46)
        (downTo p66 p56)
        (upTo p56 p66)
        (leftTo p55 p56)
        (rightTo p56 p55)
        (upTo p48 p58)
        (downTo p58 p48)
        (downTo p68 p58)
        (upTo p58 p68)
        (upTo p51 p61)
        (downTo p61 p51)
        (downTo p71 p61)
        (upTo p61 p71)
        (upTo p53 p63)
        (downTo p63 p53)
        (downTo p73 p63)
        (upTo p63 p73)
        (upTo p55 p65)
        (downTo p65 p55)
        (downTo p75 p65)
        (upTo p65 p75)
        (rightTo p66 p65)
        (leftTo p65 p66)
        (upTo p56 p66)
        (downTo p66 p56)
        (downTo p76 p66)
        (upTo p66 p76)
        (leftTo p65 p66)
        (rightTo p66 p65)
        (rightTo p67 p66)
        (leftTo p66 p67)
        (downTo p77 p67)
        (upTo p67 p77)
        (leftTo p66 p67)
        (rightTo p67 p66)
        (rightTo p68 p67)
        (leftTo p67 p68)
        (upTo p58 p68)
        (downTo p68 p58)
        (downTo p78 p68)
        (upTo p68 p78)
        (leftTo p67 p68)
        (rightTo p68 p67)
        (rightTo p69 p68)
        (leftTo p68 p69)
        (downTo p79 p69)
        (upTo p69 p79)
        (leftTo p68 p69)
        (rightTo p69 p68)
        (downTo p80 p70)
        (upTo p70 p80)
        (rightTo p71 p70)
        (leftTo p70 p71)
        (upTo p61 p71)
        (downTo p71 p61)
        (leftTo p70 p71)
        (rightTo p71 p70)
        (rightTo p72 p71)
        (leftTo p71 p72)
        (downTo p82 p72)
        (upTo p72 p82)
        (leftTo p71 p72)
        (rightTo p72 p71)
        (rightTo p73 p72)
        (leftTo p72 p73)
        (upTo p63 p73)
        (downTo p73 p63)
        (downTo p83 p73)
        (upTo p73 p83)
        (leftTo p72 p73)
        (rightTo p73 p72)
        (upTo p65 p75)
        (downTo p75 p65)
        (downTo p85 p75)
        (upTo p75 p85)
        (rightTo p76 p75)
        (leftTo p75 p76)
        (upTo p66 p76)
        (downTo p76 p66)
        (downTo p86 p76)
        (upTo p76 p86)
        (leftTo p75 p76)
        (rightTo p76 p75)
        (rightTo p77 p76)
        (leftTo p76 p77)
        (upTo p67 p77)
        (downTo p77 p67)
        (downTo p87 p77)
        (upTo p77 p87)
        (leftTo p76 p77)
        (rightTo p77 p76)
        (rightTo p78 p77)
        (leftTo p77 p78)
        (upTo p68 p78)
        (downTo p78 p68)
        (leftTo p77 p78)
        (rightTo p78 p77)
        (rightTo p79 p78)
        (leftTo p78 p79)
        (upTo p69 p79)
        (downTo p79 p69)
        (leftTo p78 p79)
        (rightTo p79 p78)
        (upTo p70 p80)
        (downTo p80 p70)
        (downTo p90 p80)
        (upTo p80 p90)
        (upTo p72 p82)
        (downTo p82 p72)
        (rightTo p83 p82)
        (leftTo p82 p83)
        (upTo p73 p83)
        (downTo p83 p73)
        (downTo p93 p83)
        (upTo p83 p93)
        (leftTo p82 p83)
        (rightTo p83 p82)
        (upTo p75 p85)
        (downTo p85 p75)
        (downTo p95 p85)
        (upTo p85 p95)
        (rightTo p86 p85)
        (leftTo p85 p86)
        (upTo p76 p86)
        (downTo p86 p76)
        (downTo p96 p86)
        (upTo p86 p96)
        (leftTo p85 p86)
        (rightTo p86 p85)
        (rightTo p87 p86)
        (leftTo p86 p87)
        (upTo p77 p87)
        (downTo p87 p77)
        (downTo p97 p87)
        (upTo p87 p97)
        (leftTo p86 p87)
        (rightTo p87 p86)
        (upTo p80 p90)
        (downTo p90 p80)
        (upTo p83 p93)
        (downTo p93 p83)
        (rightTo p94 p93)
        (leftTo p93 p94)
        (leftTo p93 p94)
        (rightTo p94 p93)
        (rightTo p95 p94)
        (leftTo p94 p95)
        (upTo p85 p95)
        (downTo p95 p85)
        (leftTo p94 p95)
        (rightTo p95 p94)
        (rightTo p96 p95)
        (leftTo p95 p96)
        (upTo p86 p96)
        (downTo p96 p86)
        (leftTo p95 p96)
        (rightTo p96 p95)
        (rightTo p97 p96)
        (leftTo p96 p97)
        (upTo p87 p97)
        (downTo p97 p87)
        (leftTo p96 p97)
        (rightTo p97 p96)
        (rightTo p98 p97)
        (leftTo p97 p98)
        (leftTo p97 p98)
        (rightTo p98 p97)
        (rightTo p99 p98)
        (leftTo p98 p99)
        (leftTo p98 p99)
        (rightTo p99 p98)
  )
  (:goal
        (and
          (oAt b11 p49)
        )
  )
)
